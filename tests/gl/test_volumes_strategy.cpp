// Strategy volumes against deferred-naive with the same cutoff (SPEC 5: all strategies give
// the same image up to float rounding). A light volume may leave out a pixel only where the
// light contributes less than the cutoff, which deferred-naive's shader also treats as zero,
// and both run the same per-light function (addLocalLight) on the same G-buffer, so the images
// agree to float rounding of a different summation order (each light added by blending).
// Bound: 1e-5 of the peak linear radiance, as for tiled and clustered. Scenes: many mixed lights, the
// camera inside point and spot volumes, volumes across the near and the far plane, lights
// behind the camera, spot cones seen edge-on, both G-buffer layouts. Counts: every light at
// most once per pixel, the per-pixel channel is the shader's counter, no pixel with direct
// light under deferred-naive is left without a light, and the pairs are at least the oracle's.
#include "support/strategy_scenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <limits>

namespace gbr::test {
namespace {

// The worst difference relative to the peak, for the report and the assertion.
double expectAgreesWithNaive(const Scene& scene, const char* what, GBufferLayoutKind layout = GBufferLayoutKind::Full) {
    const RenderOptions naive_options{.strategy = LightingStrategy::DeferredNaive, .gbuffer = layout, .cutoff = 1e-3};
    const FrameResult naive = renderOrFail(scene, naive_options);
    const double peak = peakOf(naive.radiance);
    EXPECT_GT(peak, 0.0) << what;
    RenderOptions o = naive_options;
    o.strategy = LightingStrategy::Volumes;
    const FrameResult volumes = renderOrFail(scene, o);
    EXPECT_EQ(volumes.plan.strategy, LightingStrategy::Volumes);
    EXPECT_EQ(volumes.radiance.pixels.size(), naive.radiance.pixels.size());
    if (volumes.radiance.pixels.size() != naive.radiance.pixels.size()) return 1.0;
    double worst = 0.0;
    for (std::size_t i = 0; i < naive.radiance.pixels.size(); ++i)
        worst = std::max(worst, double(std::abs(volumes.radiance.pixels[i] - naive.radiance.pixels[i])));
    EXPECT_LE(worst, 1e-5 * peak) << what << ": peak " << peak;
    EXPECT_EQ(volumes.covered_pixels, naive.covered_pixels) << what;
    // Volumes evaluate no more than every light at every pixel; at least what reaches the
    // cutoff (the oracle, counted on the clustered lists, which hold every light that reaches).
    EXPECT_LE(volumes.pixel_light_pairs, naive.pixel_light_pairs) << what;
    o.strategy = LightingStrategy::Clustered;
    o.oracle = true;
    const FrameResult oracle = renderOrFail(scene, o);
    EXPECT_TRUE(oracle.oracle_counted);
    EXPECT_GE(volumes.pixel_light_pairs, oracle.oracle_pairs) << what;
    std::printf("[ volumes  ] %s (%s): worst %.3g of the peak %.4g; pairs %llu, oracle %llu, naive %llu\n", what,
                gbufferLayoutName(layout), worst / peak, peak, (unsigned long long)volumes.pixel_light_pairs,
                (unsigned long long)oracle.oracle_pairs, (unsigned long long)naive.pixel_light_pairs);
    return worst / peak;
}

Light spotLight(glm::dvec3 position, glm::dvec3 direction, double cutoff_deg, double intensity) {
    Light l;
    l.type = LightType::Spot;
    l.position = position;
    l.direction = glm::normalize(direction);
    l.cutoff_deg = cutoff_deg;
    l.intensity = glm::dvec3(intensity);
    l.attenuation = {1, 0, 1};
    return l;
}

// A few spots wider than a hemisphere: their volumes are spheres.
TEST(VolumesStrategy, ManyMixedLightsAgreeWithDeferredNaive) {
    expectAgreesWithNaive(manyMixedLights(96, 64, true), "300 mixed lights");
}

TEST(VolumesStrategy, ManyMixedLightsAgreeWithDeferredNaiveOnTheCompactLayout) {
    expectAgreesWithNaive(manyMixedLights(96, 64, true), "300 mixed lights", GBufferLayoutKind::Compact);
}

TEST(VolumesStrategy, CameraInsideVolumesAndVolumesAcrossTheNearPlane) {
    Scene s = floorScene(96, 64);
    lookAt(s, {0, 1.0, 2.5}, {0, 0.3, 0});
    s.lights.push_back(pointLight({0, 1.0, 2.4}, 2.0));    // just in front of the eye: the eye is inside
    s.lights.push_back(pointLight({0.3, 1.0, 2.55}, 1.0));  // behind the eye, reaching forward
    s.lights.push_back(pointLight({0.0, 1.0, 2.5 - 0.5 * s.camera.near}, 0.2));  // between eye and near plane
    // A spot just behind the eye, pointing where the camera looks: the eye inside its cone.
    s.lights.push_back(spotLight({0, 1.05, 2.6}, glm::dvec3(0, 0.3, 0) - glm::dvec3(0, 1.0, 2.5), 30.0, 1.5));
    s.lights.push_back(pointLight({-1, 0.2, 0}, 0.5));
    for (GBufferLayoutKind layout : {GBufferLayoutKind::Full, GBufferLayoutKind::Compact})
        expectAgreesWithNaive(s, "camera inside volumes, volumes across the near plane", layout);
}

TEST(VolumesStrategy, LightsBehindTheCamera) {
    Scene s = floorScene(96, 64);
    lookAt(s, {0, 1.5, 3.0}, {0, 0.3, 0});
    s.lights.push_back(pointLight({0, 0.8, 5.0}, 3.0));   // behind, its volume reaching the view
    s.lights.push_back(pointLight({1.5, 1.2, 4.0}, 0.8));
    s.lights.push_back(spotLight({-0.5, 2.0, 5.0}, {0.1, -0.5, -1.0}, 25.0, 4.0));  // behind, shining past the eye
    s.lights.push_back(pointLight({0, 0.3, 20.0}, 0.5));  // far behind: its volume misses the view
    expectAgreesWithNaive(s, "lights behind the camera");
}

TEST(VolumesStrategy, VolumesAcrossTheFarPlane) {
    Scene s = floorScene(96, 64);
    s.camera.far = 6.0;  // the floor runs past it: the farthest pixels are background
    lookAt(s, {0, 1.2, 3.0}, {0, 0.3, -2.0});
    s.lights.push_back(pointLight({0.5, 0.3, -2.4}, 1.5));   // its sphere crosses the far plane
    s.lights.push_back(spotLight({-0.5, 1.0, -1.5}, {0, -0.3, -1.0}, 30.0, 2.0));  // its cone too
    s.lights.push_back(pointLight({0.0, 0.5, 1.0}, 0.5));
    expectAgreesWithNaive(s, "volumes across the far plane");
}

TEST(VolumesStrategy, SpotConesSeenEdgeOn) {
    Scene s = floorScene(96, 64);
    lookAt(s, {0, 0.6, 3.0}, {0, 0.4, 0});
    for (int k = 0; k < 8; ++k)  // beside the view axis, pointing across it, narrow to wide
        s.lights.push_back(spotLight({-1.4 + 0.4 * k, 0.6, 1.0}, {k % 2 ? 1.0 : -1.0, -0.05, -0.2}, 10.0 + 5.0 * k, 0.8));
    // A cone whose side lies along the view ray through the image centre (apex at eye height).
    s.lights.push_back(spotLight({0.0, 0.6, 1.5}, glm::normalize(glm::dvec3(0, 0.4 - 0.6, -3.0)) +
                                                      glm::dvec3(0.0, -std::tan(glm::radians(12.0)), 0.0), 12.0, 1.0));
    for (GBufferLayoutKind layout : {GBufferLayoutKind::Full, GBufferLayoutKind::Compact})
        expectAgreesWithNaive(s, "edge-on spots", layout);
}

TEST(VolumesStrategy, OrthographicCameraWithAnInfiniteFarPlane) {
    Scene s = floorScene(96, 64);
    s.camera.projection = Projection::Orthographic;
    s.camera.ortho_half_height = 2.0;
    s.camera.far = std::numeric_limits<double>::infinity();
    lookAt(s, {0, 3.0, 4.0}, {0, 0.3, 0});
    s.lights.push_back(pointLight({0.5, 0.4, 0.5}, 1.0));
    s.lights.push_back(pointLight({0.0, 3.0, 4.1}, 2.0));  // at the eye, reaching the scene
    s.lights.push_back(spotLight({-1.0, 1.0, 1.0}, {0.5, -1.0, -0.5}, 25.0, 2.0));
    expectAgreesWithNaive(s, "orthographic");
}

TEST(VolumesStrategy, UnboundedLightsCoverEveryPixel) {
    // No cutoff and no distance falloff: no finite volume, a fullscreen triangle per light.
    Scene s = floorScene(64, 36);
    lookAt(s, {0, 2.0, 3.0}, {0, 0.3, 0});
    Light l = pointLight({0.5, 1.0, 0.5}, 0.3);
    l.attenuation = {1, 0, 0};
    s.lights.push_back(l);
    s.lights.push_back(pointLight({-0.5, 0.5, 0.0}, 0.5));
    const RenderOptions naive{.strategy = LightingStrategy::DeferredNaive, .cutoff = 0.0};
    const FrameResult a = renderOrFail(s, naive);
    RenderOptions o = naive;
    o.strategy = LightingStrategy::Volumes;
    const FrameResult b = renderOrFail(s, o);
    ASSERT_EQ(a.radiance.pixels.size(), b.radiance.pixels.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.radiance.pixels.size(); ++i)
        worst = std::max(worst, double(std::abs(a.radiance.pixels[i] - b.radiance.pixels[i])));
    EXPECT_LE(worst, 1e-5 * peakOf(a.radiance));
    // Cutoff 0: both lights reach every covered pixel, each evaluated once there.
    EXPECT_EQ(b.pixel_light_pairs, 2 * b.covered_pixels);
}

TEST(VolumesStrategy, EachLightIsEvaluatedOncePerPixelInsideItsVolume) {
    // Six lights whose volumes hold the whole visible scene and the eye: every covered pixel
    // is shaded by each exactly once (back faces of a convex proxy cover a pixel once).
    Scene s = floorScene(64, 36);
    s.instances.resize(2);  // the floor and the sphere
    lookAt(s, {0, 1.5, 2.5}, {0, 0.3, 0});
    for (int k = 0; k < 6; ++k) {
        Light l = pointLight({0.3 * k - 0.75, 0.8, 0.2 * k}, 10.0);
        l.attenuation = {1, 0, 0.01};  // reach sqrt((10 / 1e-3 - 1) / 0.01) = 1000 m
        s.lights.push_back(l);
    }
    const FrameResult f = renderOrFail(s, {.strategy = LightingStrategy::Volumes, .dump = true});
    ASSERT_TRUE(f.dump);
    std::size_t covered = 0;
    for (std::size_t i = 0; i < f.dump->light_count.size(); i += 4) {
        if (f.radiance.pixels[i + 3] == 0.0f) {
            EXPECT_EQ(f.dump->light_count[i], 0.0f) << "background pixel " << i / 4;
            continue;
        }
        ++covered;
        ASSERT_EQ(f.dump->light_count[i], 6.0f) << "pixel " << i / 4;
    }
    EXPECT_EQ(covered, f.covered_pixels);
    EXPECT_EQ(f.pixel_light_pairs, 6 * covered);
}

TEST(VolumesStrategy, TheDumpsLightChannelIsWhatTheVolumesEvaluated) {
    Scene s = floorScene(64, 36);
    lookAt(s, {0, 2.5, 4}, {0, 0.3, 0});
    for (int k = 0; k < 40; ++k) {
        Light l = k % 4 ? pointLight({-3.0 + 0.15 * k, 0.3, (k % 5) - 2.0}, 0.05)
                        : spotLight({-3.0 + 0.15 * k, 0.8, (k % 5) - 2.0}, {0.2, -1.0, 0.1}, 30.0, 0.05);
        l.attenuation = {1, 0, 25};  // reach sqrt(0.05 / 1e-3 - 1) / 5 = 1.4 m: a few per pixel
        s.lights.push_back(l);
    }
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = glm::dvec3(0.1);
    s.lights.push_back(sun);
    const FrameResult f = renderOrFail(s, {.strategy = LightingStrategy::Volumes, .dump = true});
    const FrameResult naive = renderOrFail(s, {.strategy = LightingStrategy::DeferredNaive, .dump = true});
    ASSERT_TRUE(f.dump && naive.dump);
    double sum = 0.0, max_count = 0.0;
    std::size_t unlit = 0;
    for (std::size_t i = 0; i < f.dump->light_count.size(); i += 4) {
        if (f.radiance.pixels[i + 3] == 0.0f) continue;
        const float count = f.dump->light_count[i];
        sum += count;
        max_count = std::max(max_count, double(count));
        ASSERT_GE(count, 1.0f) << "the directional light is evaluated everywhere";
        if (count == 1.0f) {
            // Only the sun: deferred-naive's local lights add nothing here. The sun's share is
            // the same float computation in both, so the terms are equal.
            ++unlit;
            for (int c = 0; c < 3; ++c) {
                EXPECT_EQ(f.dump->diffuse[i + c], naive.dump->diffuse[i + c]) << "pixel " << i / 4;
                EXPECT_EQ(f.dump->specular[i + c], naive.dump->specular[i + c]) << "pixel " << i / 4;
            }
        }
        // The dump's terms still sum to the pixel (to float rounding of the blend order).
        for (int c = 0; c < 3; ++c) {
            const double terms = double(f.dump->ambient[i + c]) + f.dump->diffuse[i + c] + f.dump->specular[i + c] +
                                 f.dump->emission[i + c];
            EXPECT_NEAR(terms, f.radiance.pixels[i + c], 1e-6 * (1.0 + terms)) << "pixel " << i / 4;
        }
    }
    // Two measurements of the same draws: the per-pixel channel and the shader's counter.
    EXPECT_EQ(std::uint64_t(sum), f.pixel_light_pairs);
    EXPECT_GT(unlit, 0u);
    EXPECT_LT(max_count, 41.0) << "the volumes left every light everywhere";
    EXPECT_GT(max_count, 1.0);
}

}  // namespace
}  // namespace gbr::test
