// The error bound of the light cutoff (SPEC 4.4): at every pixel, what --cutoff EPS
// removes from the image is less than EPS x R x (the lights the cutoff culls at that pixel),
// R the largest material reflectance (lighting/cutoff_bound.h), and never more than the
// scene-wide bound --explain and --stats report.
//
// Measured as the difference between the same renderer at EPS and at 0 (exact): the same
// rasterisation and the same float inputs, so the only other difference is the rounding of a
// sum with fewer terms. Slack for that: 1e-6 of the pixel's exact value plus 1e-7 absolute
// (float's unit roundoff is 6e-8; a few dozen terms at most). The lights culled at a pixel
// are counted in double from the dump's world position, with the cutoff's own test.
#include "support/gl_test_support.h"

#include "scene/light_generator.h"
#include "scene/scene_loader.h"
#include "util/resources.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace gbr::test {
namespace {

// Lights whose incident intensity the cutoff rejects at world point p (and whose range, if
// any, would not already give zero there).
int culledAt(const Scene& scene, const glm::dvec3& p, double eps) {
    int n = 0;
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Directional) continue;
        const double peak = std::max({l.intensity.r, l.intensity.g, l.intensity.b});
        if (!(peak > 0.0)) continue;
        const double d = glm::length(p - l.position);
        if (l.range && d >= *l.range) continue;
        const double falloff = l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d;
        if (peak / falloff < eps) ++n;
    }
    return n;
}

void expectCutoffWithinBound(const Scene& scene, double eps) {
    RenderOptions exact{.strategy = LightingStrategy::DeferredNaive, .cutoff = 0.0, .dump = true};
    RenderOptions cut = exact;
    cut.cutoff = eps;
    const FrameResult a = renderOrFail(scene, exact);
    const FrameResult b = renderOrFail(scene, cut);
    ASSERT_TRUE(a.dump && b.dump);
    const double reflectance = b.plan.cutoff.reflectance;
    EXPECT_GT(b.plan.cutoff.limited_lights, 0u) << "the scene must have lights the cutoff limits";
    double worst_ratio = 0.0, worst_error = 0.0;
    std::size_t pixels_with_error = 0;
    const std::size_t n = a.radiance.pixels.size() / 4;
    for (std::size_t i = 0; i < n; ++i) {
        if (a.radiance.pixels[i * 4 + 3] == 0.0f) continue;  // background
        const float* w = &a.dump->world_position[i * 4];
        const int culled = culledAt(scene, glm::dvec3(w[0], w[1], w[2]), eps);
        const double bound = eps * reflectance * culled;
        for (int c = 0; c < 3; ++c) {
            const double exact_value = a.radiance.pixels[i * 4 + c];
            const double error = std::abs(exact_value - double(b.radiance.pixels[i * 4 + c]));
            const double slack = 1e-6 * std::abs(exact_value) + 1e-7;
            EXPECT_LE(error, bound + slack) << "pixel " << i << " channel " << c << ": " << culled
                                            << " lights culled there";
            if (error > slack) {
                ++pixels_with_error;
                worst_ratio = std::max(worst_ratio, error / bound);
            }
            worst_error = std::max(worst_error, error);
        }
        if (testing::Test::HasFailure()) return;
    }
    EXPECT_LE(worst_error, b.plan.cutoff.max_error()) << "the scene-wide bound of --explain";
    EXPECT_GT(pixels_with_error, 0u) << "the cutoff changed nothing: the test would prove nothing";
    std::printf("[cutoff] eps %g: %zu channel values changed, worst error %.3g, worst error/bound %.3f, "
                "scene bound %.3g (%zu lights limited, R %.3g)\n",
                eps, pixels_with_error, worst_error, worst_ratio, b.plan.cutoff.max_error(),
                b.plan.cutoff.limited_lights, reflectance);
}

// Point and spot lights without a range, of intensities from dim to bright, over a floor and
// a sphere: the cutoff culls many of them somewhere in the image.
Scene rangelessLights() {
    Scene s = emptyScene(96, 54);
    Material m;
    m.name = "shiny";
    m.k_diffuse = 0.6;
    m.k_specular = 0.3;
    const int mat = addMaterial(s, m);
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(12, 1, 12)), mat);
    addInstance(s, addMesh(s, PrimitiveKind::Sphere), glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.6, 0)), mat);
    lookAt(s, {0, 3, 6}, {0, 0.3, 0});
    for (int k = 0; k < 40; ++k) {
        Light l;
        l.type = k % 4 == 3 ? LightType::Spot : LightType::Point;
        const double a = k * 0.9;
        l.position = glm::dvec3((1.0 + 0.12 * k) * std::cos(a), 0.4 + 0.03 * k, (1.0 + 0.12 * k) * std::sin(a));
        l.direction = glm::normalize(glm::dvec3(-std::cos(a), -1.0, -std::sin(a)));
        l.cutoff_deg = 50.0;
        l.intensity = glm::dvec3(0.02 + 0.01 * (k % 9), 0.03, 0.015 * (k % 5));
        l.attenuation = glm::dvec3(1, 0, 1);
        s.lights.push_back(l);
    }
    return s;
}

TEST(CutoffBound, HoldsPerPixelOnRangelessLights) {
    const Scene s = rangelessLights();
    for (double eps : {1e-3, 1e-2}) expectCutoffWithinBound(s, eps);
}

// The benchmark scene's generated lights have a range, which bounds most of them before the
// cutoff does: only EPS = 1e-2 culls some (1e-3 changes no pixel, so it would prove nothing).
TEST(CutoffBound, HoldsPerPixelOnTheBenchmarkScene) {
    const auto text = findResource("scenes/many-lights.json");
    ASSERT_TRUE(text);
    auto scene = parseSceneJson(*text, "many-lights.json", ".", {});
    ASSERT_TRUE(scene) << scene.error().message;
    ASSERT_TRUE(rescaleGenerators(*scene, 64));
    scene->image.width = 96;
    scene->image.height = 54;
    expectCutoffWithinBound(*scene, 1e-2);
}

TEST(CutoffBound, ExactCutoffReportsNoBound) {
    const FrameResult f = renderOrFail(rangelessLights(), {.cutoff = 0.0});
    EXPECT_EQ(f.plan.cutoff.limited_lights, 0u);
    EXPECT_EQ(f.plan.cutoff.max_error(), 0.0);
}

}  // namespace
}  // namespace gbr::test
