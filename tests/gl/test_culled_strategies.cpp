// Strategies tiled and clustered against deferred-naive with the same cutoff (SPEC 5: all
// strategies give the same image up to float rounding): culling may drop a light only where
// it contributes less than the cutoff, which deferred-naive's shader also treats as zero, so
// the images agree to float rounding of a different summation order. Bound: 1e-5 of the peak
// linear radiance (float rounding of a sum of ~300 terms, with room). Scenes: many mixed lights, the camera inside a light's
// reach, a light whose reach crosses the near plane, lights behind the camera, spot cones
// seen edge-on. Tiled runs with its lights culled on the CPU and on the GPU (--culling).
// Counts: the pairs a strategy evaluates are at least the oracle's.
#include "support/strategy_scenes.h"

#include "scene/scene_loader.h"

#include <filesystem>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace gbr::test {
namespace {

// The culled strategies as the tests run them: tiled with its lights culled on the CPU and on
// the GPU, and clustered.
struct Culled {
    LightingStrategy strategy;
    LightCulling culling;
    const char* name;
};
constexpr Culled kCulled[] = {{LightingStrategy::Tiled, LightCulling::Cpu, "tiled/cpu"},
                              {LightingStrategy::Tiled, LightCulling::Gpu, "tiled/gpu"},
                              {LightingStrategy::Clustered, LightCulling::Auto, "clustered"}};

void expectAgreesWithNaive(const Scene& scene, const char* what, double cutoff = 1e-3) {
    const RenderOptions naive_options{.strategy = LightingStrategy::DeferredNaive, .cutoff = cutoff};
    const FrameResult naive = renderOrFail(scene, naive_options);
    const double peak = peakOf(naive.radiance);
    ASSERT_GT(peak, 0.0) << what;
    std::uint64_t oracle = 0;  // counted on the CPU lists (tiled/cpu runs first)
    for (const Culled& c : kCulled) {
        RenderOptions o = naive_options;
        o.strategy = c.strategy;
        o.culling = c.culling;
        o.oracle = true;  // the GPU culling counts no oracle: it is checked against tiled/cpu's
        const FrameResult culled = renderOrFail(scene, o);
        ASSERT_EQ(culled.radiance.pixels.size(), naive.radiance.pixels.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < naive.radiance.pixels.size(); ++i)
            worst = std::max(worst, double(std::abs(culled.radiance.pixels[i] - naive.radiance.pixels[i])));
        EXPECT_LE(worst, 1e-5 * peak) << what << ", " << c.name << ": peak " << peak;
        EXPECT_EQ(culled.covered_pixels, naive.covered_pixels) << what;
        EXPECT_EQ(culled.culling.culling, c.culling == LightCulling::Gpu ? LightCulling::Gpu : LightCulling::Cpu)
            << what << ", " << c.name;
        // Culled lists evaluate no more than every light, and at least what reaches.
        EXPECT_LE(culled.pixel_light_pairs, naive.pixel_light_pairs) << what << ", " << c.name;
        if (c.culling != LightCulling::Gpu) {
            ASSERT_TRUE(culled.oracle_counted);
            oracle = culled.oracle_pairs;
        }
        EXPECT_GE(culled.pixel_light_pairs, oracle) << what << ", " << c.name;
    }
}

TEST(CulledStrategies, ManyMixedLightsAgreeWithDeferredNaive) {
    expectAgreesWithNaive(manyMixedLights(128, 72, false), "300 mixed lights");
}

// `--tile-size`: smaller tiles make shorter lists, but a list differs from another only by
// lights that add exactly zero at its pixels, and every list sums in ascending light order,
// so the image is the same to the bit at every tile size; the evaluated pairs shrink with
// the tiles and stay at least the oracle's.
TEST(CulledStrategies, EveryTileSizeGivesTheSameImageToTheBit) {
    Scene s = floorScene(128, 72);
    lookAt(s, {0, 2.5, 4}, {0, 0.3, 0});
    for (int k = 0; k < 200; ++k) {
        const double a = k * 0.53;
        Light l = pointLight({3.0 * std::cos(a) * (0.1 + 0.004 * k), 0.3, 3.0 * std::sin(a) * (0.1 + 0.004 * k)}, 0.05);
        l.range = 0.8;
        if (k % 2) {
            l.type = LightType::Spot;
            l.direction = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
            l.cutoff_deg = 40.0;
        }
        s.lights.push_back(l);
    }
    std::uint64_t oracle = 0;  // from the CPU lists (tiled/cpu runs first; the GPU counts none)
    for (const Culled& c : kCulled) {
        RenderOptions o{.strategy = c.strategy, .culling = c.culling, .oracle = true};
        const FrameResult base = renderOrFail(s, o);
        ASSERT_GT(peakOf(base.radiance), 0.0);
        if (base.oracle_counted) oracle = base.oracle_pairs;
        for (int tile : {4, 8, 32}) {
            o.tile_size = tile;
            const FrameResult other = renderOrFail(s, o);
            ASSERT_EQ(other.radiance.pixels.size(), base.radiance.pixels.size());
            std::size_t differing = 0;
            for (std::size_t i = 0; i < base.radiance.pixels.size(); ++i)
                differing += other.radiance.pixels[i] != base.radiance.pixels[i];
            EXPECT_EQ(differing, 0u) << c.name << " tile " << tile;
            EXPECT_GE(other.pixel_light_pairs, other.oracle_counted ? other.oracle_pairs : oracle) << c.name << " tile " << tile;
            if (tile < 16) {
                EXPECT_LT(other.pixel_light_pairs, base.pixel_light_pairs) << c.name << " tile " << tile;
            }
        }
    }
}

TEST(CulledStrategies, CameraInsideALightsReachAndReachAcrossTheNearPlane) {
    Scene s = floorScene(96, 54);
    lookAt(s, {0, 1.0, 2.5}, {0, 0.3, 0});
    s.lights.push_back(pointLight({0, 1.0, 2.4}, 2.0));    // just in front of the eye: the eye is inside
    s.lights.push_back(pointLight({0.3, 1.0, 2.55}, 1.0));  // behind the near plane, reaching forward
    s.lights.push_back(pointLight({0, 0.8, 5.0}, 3.0));     // behind the camera
    s.lights.push_back(pointLight({-1, 0.2, 0}, 0.5));
    expectAgreesWithNaive(s, "camera inside a light");
}

// A 7 x 5 grid of point lights of `intensity` across the view, 2.5 m behind the eye.
std::vector<Light> lightGridBehindTheEye(const Camera& camera, double intensity) {
    const glm::dvec3 right = glm::normalize(glm::cross(camera.forward, camera.up));
    const glm::dvec3 up = glm::cross(right, camera.forward);
    std::vector<Light> grid;
    for (int i = -3; i <= 3; ++i)
        for (int j = -2; j <= 2; ++j)
            grid.push_back(
                pointLight(camera.position - 2.5 * camera.forward + 0.45 * i * right + 0.3 * j * up, intensity));
    return grid;
}

// Ranged point lights behind the eye whose spheres reach the floor at the bottom of the image
// (the case an external check reported: a light 2.5 m behind the eye, range 5). A centre
// behind the eye lies outside both side planes of the tile column (and row) its mirror image
// projects into, and the edge test once measured the distance to the wrong one of them,
// dropping lights from tiles they light. A 7 x 5 grid of such lights across the view, at the
// cutoff and without one (the range alone bounds them: no distance falloff), no ambient.
TEST(CulledStrategies, RangedLightsBehindTheEyeReachingIntoTheView) {
    Scene s = floorScene(96, 54, 16.0);
    s.ambient = glm::dvec3(0.0);
    lookAt(s, {0, 1.2, 3}, {0, 0, 0});
    s.camera.fov_y_deg = 80.0;
    for (Light l : lightGridBehindTheEye(s.camera, 0.1)) {
        l.attenuation = {1, 0, 0};
        l.range = 5.0;
        s.lights.push_back(l);
    }
    expectAgreesWithNaive(s, "ranged lights behind the eye, cutoff 0", 0.0);
    expectAgreesWithNaive(s, "ranged lights behind the eye, cutoff 1e-3", 1e-3);
}

// The same with unranged lights that only the cutoff bounds (1e-3: intensity 0.026 under
// 1 + d^2 falls below it at 5 m), the case the external check reported for clustered.
TEST(CulledStrategies, UnrangedLightsBehindTheEyeBoundedByTheCutoff) {
    Scene s = floorScene(96, 54, 16.0);
    s.ambient = glm::dvec3(0.0);
    lookAt(s, {0, 1.2, 3}, {0, 0, 0});
    s.camera.fov_y_deg = 80.0;
    for (Light l : lightGridBehindTheEye(s.camera, 0.026)) {
        l.attenuation = {1, 0, 1};
        s.lights.push_back(l);
    }
    expectAgreesWithNaive(s, "unranged lights behind the eye, cutoff 1e-3", 1e-3);
}

// An orthographic camera with an infinite far plane: its depth is linear over 1e7 m
// (frame/view.h), so one step of the float depth buffer spans about 0.6 m, and tile depth
// bounds read from it are that far from the G-buffer positions the shader slices and lights.
// Without widening the bounds by depth steps, clustered lost 0.92 of the peak here.
TEST(CulledStrategies, OrthographicCameraWithAnInfiniteFarPlane) {
    Scene s = floorScene(96, 54, 16.0);
    s.ambient = glm::dvec3(0.0);
    lookAt(s, {3, 1.9, -0.3}, {-1, 0.7, -1});
    s.camera.projection = Projection::Orthographic;
    s.camera.ortho_half_height = 1.2;
    s.camera.near = 0.3;
    s.camera.far = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 12; ++k) {
        Light l = pointLight({-4.0 + 0.7 * k, 0.3 + 0.1 * k, -6.0 + 0.5 * k}, 0.4);
        l.attenuation = {0, 0, 1};
        l.range = 2.0 + 0.4 * k;
        s.lights.push_back(l);
    }
    expectAgreesWithNaive(s, "orthographic, infinite far, cutoff 0", 0.0);
    expectAgreesWithNaive(s, "orthographic, infinite far, cutoff 1e-3", 1e-3);
}

// An orthographic camera with an infinite far plane passes geometry up to a depth step
// (0.6 m) behind its near plane, here the floor behind the eye, at negative view depth; the
// shader puts such pixels in the first slice, which must then hold the lights that reach
// them: here a light behind the eye's plane (a scene the randomized test found, seed 2326).
TEST(CulledStrategies, OrthographicCameraShadesGeometryBehindTheEye) {
    Scene s = floorScene(96, 54, 16.0);
    s.ambient = glm::dvec3(0.0);
    s.camera.position = {2.16768, 1.41918, 3.55317};
    s.camera.forward = glm::normalize(glm::dvec3(-0.232218, -0.23882, -0.942889));
    s.camera.projection = Projection::Orthographic;
    s.camera.ortho_half_height = 3.03942;
    s.camera.near = 0.0636684;
    s.camera.far = std::numeric_limits<double>::infinity();
    Light l = pointLight({3.04987, 1.82041, 6.62412}, 0.686562);
    l.attenuation = {1, 0, 0};
    l.range = 4.7642;
    s.lights.push_back(l);
    expectAgreesWithNaive(s, "orthographic, geometry behind the eye, cutoff 0", 0.0);
    expectAgreesWithNaive(s, "orthographic, geometry behind the eye, cutoff 1e-3", 1e-3);
}

TEST(CulledStrategies, SpotConesSeenEdgeOn) {
    Scene s = floorScene(96, 54);
    lookAt(s, {0, 0.6, 3.0}, {0, 0.4, 0});
    for (int k = 0; k < 8; ++k) {
        Light l;
        l.type = LightType::Spot;
        l.position = glm::dvec3(-1.4 + 0.4 * k, 0.6, 1.0);  // beside the view axis, pointing across it
        l.direction = glm::normalize(glm::dvec3(k % 2 ? 1.0 : -1.0, -0.05, -0.2));
        l.cutoff_deg = 10.0 + 5.0 * k;
        l.intensity = glm::dvec3(0.8);
        l.attenuation = {1, 0, 1};
        s.lights.push_back(l);
    }
    expectAgreesWithNaive(s, "edge-on spots");
}

TEST(CulledStrategies, TheDumpsLightChannelIsWhatTheStrategyEvaluated) {
    Scene s = floorScene(64, 36);
    lookAt(s, {0, 2.5, 4}, {0, 0.3, 0});
    for (int k = 0; k < 40; ++k) {
        Light l = pointLight({-3.0 + 0.15 * k, 0.3, (k % 5) - 2.0}, 0.05);
        l.attenuation = {1, 0, 25};  // reach sqrt(0.05 / 1e-3 - 1) / 5 = 1.4 m: a few per pixel
        s.lights.push_back(l);
    }
    for (const Culled& c : {Culled{LightingStrategy::DeferredNaive, LightCulling::Auto, "deferred-naive"}, kCulled[0],
                            kCulled[1], kCulled[2]}) {
        const LightingStrategy strategy = c.strategy;
        const FrameResult f = renderOrFail(s, {.strategy = strategy, .culling = c.culling, .dump = true});
        ASSERT_TRUE(f.dump) << c.name;
        double sum = 0.0, max_count = 0.0;
        for (std::size_t i = 0; i < f.dump->light_count.size(); i += 4) {
            if (f.radiance.pixels[i + 3] == 0.0f) continue;
            sum += f.dump->light_count[i];
            max_count = std::max(max_count, double(f.dump->light_count[i]));
        }
        // Two measurements of the same loop: the per-pixel channel and the shader's counter.
        EXPECT_EQ(std::uint64_t(sum), f.pixel_light_pairs) << c.name;
        if (strategy == LightingStrategy::DeferredNaive) {
            EXPECT_EQ(max_count, 40.0);
        } else {
            EXPECT_LT(max_count, 40.0) << c.name << ": culling left every light everywhere";
        }
    }
}

// --cutoff 0 (exact) leaves lights without a range unbounded: a spot's padded cone would
// have its apex infinitely far back, which once dropped the showcase's spot from every list
// (relative RMSE 0.27 against deferred-naive). Unbounded lights reach every cell.
TEST(CulledStrategies, ExactCutoffKeepsUnboundedPointsAndSpots) {
    Scene s = builtinShowcaseScene();
    s.image.width = 96;
    s.image.height = 54;
    expectAgreesWithNaive(s, "showcase, cutoff 0", 0.0);
}

// No cap on a list: 3000 lights that all reach one tile are all listed and all evaluated, and
// the image agrees with deferred-naive and between the CPU's and the GPU's culling. The
// lights sit in a 2 cm cluster over the floor, each reaching 5 cm (attenuation 1 + 400 d^2
// at cutoff 1e-3 with intensity 1e-3 x 2: sqrt(1 / 400) m), so they touch only the tiles
// under them; 3000 x 2^-24 of the peak is float rounding's share of the 1e-5 bound.
TEST(CulledStrategies, ThreeThousandLightsInOneTileAreAllListed) {
    Scene s = floorScene(64, 36);
    lookAt(s, {0, 1.0, 1.0}, {0, 0, 0});
    for (int k = 0; k < 3000; ++k) {
        const double a = k * 2.399963;  // the golden angle: a disc of lights
        const double r = 0.01 * std::sqrt((k + 0.5) / 3000.0);
        Light l = pointLight({r * std::cos(a), 0.02, r * std::sin(a)}, 2e-3);
        l.attenuation = {1, 0, 400};
        s.lights.push_back(l);
    }
    const FrameResult naive = renderOrFail(s, {.strategy = LightingStrategy::DeferredNaive});
    const double peak = peakOf(naive.radiance);
    ASSERT_GT(peak, 0.0);
    // The last run turns every skip off, which also compiles the GPU loops' long form
    // (GBR_LONG_LIGHT_LOOPS: two lights an iteration), otherwise used above 32,000 lights.
    for (auto [culling, long_loops] : {std::pair{LightCulling::Cpu, false}, std::pair{LightCulling::Gpu, false},
                                       std::pair{LightCulling::Gpu, true}}) {
        const FrameResult f = renderOrFail(
            s, {.strategy = LightingStrategy::Tiled, .culling = culling, .dump = true, .disable_skips = long_loops});
        ASSERT_TRUE(f.dump);
        double worst = 0.0, most = 0.0;
        for (std::size_t i = 0; i < naive.radiance.pixels.size(); ++i)
            worst = std::max(worst, double(std::abs(f.radiance.pixels[i] - naive.radiance.pixels[i])));
        for (std::size_t i = 0; i < f.dump->light_count.size(); i += 4) most = std::max(most, double(f.dump->light_count[i]));
        EXPECT_LE(worst, 1e-5 * peak) << cullingName(culling) << (long_loops ? ", long loops" : "");
        EXPECT_EQ(f.culling.culling, culling);
        EXPECT_EQ(f.culling.max_list, 3000u) << cullingName(culling);
        EXPECT_EQ(most, 3000.0) << cullingName(culling) << ": the lights channel of the busiest pixel";
        // Only the tiles under the disc list the lights: a few of the 4 x 3 tiles.
        EXPECT_LT(f.culling.listed_pairs, 3000u * f.culling.cells) << cullingName(culling);
    }
}

// Per-pixel metallic and roughness (a metallicRoughness texture) reach the lists' loop as
// they reach deferred-naive's: the lists once shaded with the material's constants.
TEST(CulledStrategies, MetallicRoughnessTexturesAgreeWithDeferredNaive) {
    const std::filesystem::path path = std::filesystem::path(GBR_GLTF_SAMPLES) / "DamagedHelmet/DamagedHelmet.glb";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "no glTF samples at " << GBR_GLTF_SAMPLES;
    auto scene = loadScene(path, {});
    ASSERT_TRUE(scene) << scene.error().message;
    scene->image.width = 96;
    scene->image.height = 54;
    expectAgreesWithNaive(*scene, "DamagedHelmet");
}

}  // namespace
}  // namespace gbr::test
