// forward and deferred-naive run the same GLSL shading on the same float inputs (the full
// G-buffer stores them as 32-bit floats), so they must agree to float rounding. Bound: 1e-5
// absolute in linear radiance (float rounding of two summation orders, with room), on scenes whose radiance is O(1).
#include "support/gl_test_support.h"
#include "support/strategy_scenes.h"

#include "scene/scene_loader.h"

#include <glm/gtc/matrix_transform.hpp>

namespace gbr::test {
namespace {

double maxDifference(const ImageRGBA& a, const ImageRGBA& b, int* coverage_differences) {
    double worst = 0.0;
    *coverage_differences = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        if (a.pixels[i + 3] != b.pixels[i + 3]) {
            ++*coverage_differences;
            continue;
        }
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, double(std::abs(a.pixels[i + c] - b.pixels[i + c])));
    }
    return worst;
}

void expectStrategiesAgree(const Scene& scene) {
    const FrameResult forward = renderOrFail(scene, {.strategy = LightingStrategy::Forward, .cutoff = 0.0});
    const FrameResult deferred = renderOrFail(scene, {.strategy = LightingStrategy::DeferredNaive, .cutoff = 0.0});
    ASSERT_EQ(forward.radiance.pixels.size(), deferred.radiance.pixels.size());
    int coverage = 0;
    EXPECT_LT(maxDifference(forward.radiance, deferred.radiance, &coverage), 1e-5);
    EXPECT_EQ(coverage, 0) << "both strategies rasterise the same triangles";
    EXPECT_GT(deferred.covered_pixels, 0u);
}

TEST(StrategiesAgree, OnTheShowcaseScene) {
    Scene scene = builtinShowcaseScene();
    scene.image.width = 160;
    scene.image.height = 90;
    expectStrategiesAgree(scene);
}

TEST(StrategiesAgree, OnManyGeneratedLightsOfEveryType) {
    Scene s = floorScene(96, 64, 10.0);
    s.ambient = glm::dvec3(0.0);  // this test's scene has no ambient
    lookAt(s, {0, 2.5, 4}, {0, 0.3, 0});
    for (int k = 0; k < 60; ++k) {
        Light l;
        l.type = LightType(k % 3);
        const double a = k * 0.7;
        l.position = glm::dvec3(3.0 * std::cos(a), 0.3 + 0.05 * k, 3.0 * std::sin(a));
        l.direction = glm::normalize(glm::dvec3(-std::cos(a), -1.0, -std::sin(a)));
        l.intensity = glm::dvec3(0.05 + 0.01 * (k % 7), 0.04, 0.06);
        l.attenuation = k % 2 ? glm::dvec3(1, 0, 1) : glm::dvec3(1, 0.2, 0.1);
        if (k % 5 == 0) l.range = 2.5;
        if (k % 4 == 0) l.inner_deg = 15.0;
        l.cutoff_deg = 40.0;
        s.lights.push_back(l);
    }
    expectStrategiesAgree(s);
}

// Lights live in a buffer sized from the scene: tens of thousands work with both strategies
// (slowly: every pixel loops over all of them), at a size that keeps the test quick.
TEST(StrategiesAgree, WithTwentyThousandPointLights) {
    Scene s = emptyScene(32, 18);
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(20, 1, 20)), 0);
    lookAt(s, {0, 4, 6}, {0, 0, 0});
    for (int k = 0; k < 20000; ++k) {
        Light l;
        l.type = LightType::Point;
        l.position = glm::dvec3((k % 200) * 0.1 - 10.0, 0.5, (k / 200) * 0.2 - 10.0);
        l.intensity = glm::dvec3(1e-4);
        s.lights.push_back(l);
    }
    const FrameResult frame = renderOrFail(s, {.strategy = LightingStrategy::DeferredNaive, .cutoff = 0.0});
    EXPECT_EQ(frame.plan.lights.lights.size(), 20000u);
    expectStrategiesAgree(s);
}

}  // namespace
}  // namespace gbr::test
