// Light generators must be reproducible on every platform (docs/scene-format.md).
#include "scene/light_generator.h"

#include "util/pi.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace gbr {
namespace {

LightGenerator spotGenerator(std::uint64_t seed) {
    LightGenerator g;
    g.prototype.type = LightType::Spot;
    g.prototype.cutoff_deg = 20.0;
    g.prototype.attenuation = {1.0, 0.0, 0.0};
    g.count = 500;
    g.seed = seed;
    g.box_min = {-10.0, 0.2, -5.0};
    g.box_max = {10.0, 3.0, 5.0};
    g.intensity_min = {0.2, 0.3, 0.4};
    g.intensity_max = {1.0, 0.9, 0.8};
    return g;
}

TEST(SplitMix64, MatchesTheReferenceSequence) {
    // Outputs of Vigna's splitmix64.c for seed 0 (also in the C++ paper P2262 examples).
    SplitMix64 random(0);
    EXPECT_EQ(random.next(), 0xe220a8397b1dcdafull);
    EXPECT_EQ(random.next(), 0x6e789e6aa1b965f4ull);
    EXPECT_EQ(random.next(), 0x06c45d188009454full);
}

TEST(SplitMix64, UnitValuesAreTop53BitsTimesTwoToMinus53) {
    SplitMix64 a(42), b(42);
    for (int i = 0; i < 1000; ++i) {
        const std::uint64_t bits = a.next();
        const double unit = b.nextUnit();
        EXPECT_EQ(unit, double(bits >> 11) / 9007199254740992.0);
        EXPECT_GE(unit, 0.0);
        EXPECT_LT(unit, 1.0);
    }
}

TEST(LightGenerator, SameSeedSameLights) {
    const auto a = generateLights(spotGenerator(7));
    const auto b = generateLights(spotGenerator(7));
    ASSERT_EQ(a.size(), 500u);
    ASSERT_EQ(b.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].position, b[i].position);
        EXPECT_EQ(a[i].intensity, b[i].intensity);
    }
}

TEST(LightGenerator, DifferentSeedDifferentLights) {
    const auto a = generateLights(spotGenerator(1));
    const auto b = generateLights(spotGenerator(2));
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i) same += a[i].position == b[i].position;
    EXPECT_EQ(same, 0u);
}

TEST(LightGenerator, FirstLightFollowsTheDocumentedDrawOrder) {
    const LightGenerator g = spotGenerator(3);
    SplitMix64 random(3);
    glm::dvec3 p, c;
    for (int i = 0; i < 3; ++i) p[i] = g.box_min[i] + random.nextUnit() * (g.box_max[i] - g.box_min[i]);
    for (int i = 0; i < 3; ++i)
        c[i] = g.intensity_min[i] + random.nextUnit() * (g.intensity_max[i] - g.intensity_min[i]);
    const auto lights = generateLights(g);
    EXPECT_EQ(lights[0].position, p);
    EXPECT_EQ(lights[0].intensity, c);
}

TEST(LightGenerator, InsideTheBoxAndIntensityRange) {
    const LightGenerator g = spotGenerator(11);
    for (const Light& light : generateLights(g)) {
        for (int i = 0; i < 3; ++i) {
            EXPECT_GE(light.position[i], g.box_min[i]);
            EXPECT_LE(light.position[i], g.box_max[i]);
            EXPECT_GE(light.intensity[i], g.intensity_min[i]);
            EXPECT_LE(light.intensity[i], g.intensity_max[i]);
        }
    }
}

TEST(LightGenerator, CopiesThePrototypeShape) {
    for (const Light& light : generateLights(spotGenerator(5))) {
        EXPECT_EQ(light.type, LightType::Spot);
        EXPECT_EQ(light.cutoff_deg, 20.0);
        EXPECT_EQ(light.attenuation, glm::dvec3(1.0, 0.0, 0.0));
    }
}

TEST(LightGenerator, FixedColourKeepsPositionsOfTheRangedOne) {
    LightGenerator ranged = spotGenerator(9);
    LightGenerator fixed = ranged;
    fixed.intensity_min = fixed.intensity_max = {0.5, 0.5, 0.5};
    const auto a = generateLights(ranged), b = generateLights(fixed);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].position, b[i].position);
        EXPECT_EQ(b[i].intensity, glm::dvec3(0.5));
    }
}

TEST(LightGenerator, DegenerateBoxPlacesEveryLightAtItsPoint) {
    LightGenerator g = spotGenerator(1);
    g.box_min = g.box_max = {1.0, 2.0, 3.0};
    for (const Light& light : generateLights(g)) EXPECT_EQ(light.position, glm::dvec3(1.0, 2.0, 3.0));
}

TEST(Hsv, ConvertsTheHexcone) {
    EXPECT_EQ(hsvToRgb({0, 1, 1}), glm::dvec3(1, 0, 0));
    EXPECT_EQ(hsvToRgb({120, 1, 1}), glm::dvec3(0, 1, 0));
    EXPECT_EQ(hsvToRgb({240, 1, 0.5}), glm::dvec3(0, 0, 0.5));
    EXPECT_EQ(hsvToRgb({360, 1, 1}), glm::dvec3(1, 0, 0)) << "360 degrees is red again";
    EXPECT_EQ(hsvToRgb({60, 1, 2}), glm::dvec3(2, 2, 0)) << "value may exceed 1 (intensity)";
    EXPECT_EQ(hsvToRgb({200, 0, 0.7}), glm::dvec3(0.7)) << "saturation 0 is grey";
    const glm::dvec3 c = hsvToRgb({30, 0.5, 0.8});
    EXPECT_DOUBLE_EQ(c.r, 0.8);   // the largest channel is the value
    EXPECT_DOUBLE_EQ(c.b, 0.4);   // the smallest is value (1 - saturation)
    EXPECT_DOUBLE_EQ(c.g, 0.6);   // halfway from red to yellow
}

LightGenerator pointGenerator(std::size_t count) {
    LightGenerator g;
    g.prototype.type = LightType::Point;
    g.count = count;
    g.seed = 5;
    g.box_min = {-10.0, 0.5, -20.0};
    g.box_max = {10.0, 1.5, 0.0};
    return g;
}

TEST(LightDensity, PointModelMatchesTheClosedForm) {
    // n = N / A * (1 / H) * integral over h in [0.5, 1.5] of pi (R^2 - h^2) dh, for R = 2.
    const LightGenerator g = pointGenerator(1000);
    const double exact = 1000.0 / 400.0 * kPi * (4.0 - (1.5 * 1.5 * 1.5 - 0.125) / 3.0);
    // Midpoint rule over 256 heights of a smooth integrand: error ~1e-6 relative.
    EXPECT_NEAR(expectedLightsPerPoint(g, 2.0), exact, 1e-5 * exact);
    EXPECT_EQ(expectedLightsPerPoint(g, 0.4), 0.0) << "no light is that close to the floor";
}

TEST(LightDensity, SpotNumericAreaAgreesWithTheDownwardClosedForm) {
    LightGenerator g = pointGenerator(1000);
    g.prototype.type = LightType::Spot;
    g.prototype.cutoff_deg = 35.0;
    g.prototype.direction = {0, -1, 0};
    LightGenerator tilted = g;
    tilted.prototype.direction = glm::normalize(glm::dvec3(1e-9, -1, 0));  // the general path
    for (double range : {0.8, 1.5, 4.0}) {
        const double closed = expectedLightsPerPoint(g, range);
        EXPECT_GT(closed, 0.0);
        // The polar midpoint grid (48 x 96) is a few tenths of a percent off at the cone's edge.
        EXPECT_NEAR(expectedLightsPerPoint(tilted, range), closed, 0.02 * closed) << range;
    }
}

TEST(LightDensity, RangeForDensityHitsItsTarget) {
    LightGenerator g = pointGenerator(1000);
    g.range_density = LightGenerator::RangeDensity{32.0, 0.0};
    for (std::size_t count : {100u, 1000u, 65536u}) {
        g.count = count;
        const auto range = rangeForDensity(g);
        ASSERT_TRUE(range.has_value());
        EXPECT_NEAR(expectedLightsPerPoint(g, *range), 32.0, 1e-9);
        EXPECT_EQ(generateLights(g)[0].range, range) << "the lights get the solved range";
    }
    g.box_max.x = g.box_min.x;
    EXPECT_FALSE(rangeForDensity(g).has_value()) << "no x/z extent";
}

TEST(LightDensity, RelativeAttenuationScalesWithTheRange) {
    LightGenerator g = pointGenerator(10);
    g.prototype.range = 4.0;
    g.relative_attenuation = glm::dvec3(1, 2, 16);
    const Light light = generatorPrototype(g);
    EXPECT_EQ(light.attenuation, glm::dvec3(1, 0.5, 1));
}

Scene sceneWithGenerators() {
    Scene scene;
    scene.source = "test";
    Light single;
    single.position = {9, 9, 9};
    scene.lights.push_back(single);
    LightGenerator a = pointGenerator(300);
    a.range_density = LightGenerator::RangeDensity{8.0, 0.0};
    a.first_light = 1;
    a.count_in_file = 300;
    LightGenerator b = spotGenerator(4);
    b.count = 100;
    b.first_light = 301;
    b.count_in_file = 100;
    for (const LightGenerator& g : {a, b}) {
        const auto lights = generateLights(g);
        scene.lights.insert(scene.lights.end(), lights.begin(), lights.end());
        scene.generators.push_back(g);
    }
    scene.lights.push_back(single);
    return scene;
}

TEST(RescaleGenerators, KeepsProportionsSingleLightsAndTheFirstLights) {
    const Scene original = sceneWithGenerators();
    for (std::size_t total : {2u, 3u, 7u, 402u, 4002u, 65536u}) {
        Scene scene = original;
        ASSERT_TRUE(rescaleGenerators(scene, total).has_value());
        ASSERT_EQ(scene.lights.size(), total);
        const LightGenerator& a = scene.generators[0];
        const LightGenerator& b = scene.generators[1];
        EXPECT_EQ(a.count + b.count, total - 2);
        // 3 : 1 as in the file, up to the rounding of one light.
        EXPECT_NEAR(double(a.count), 0.75 * double(total - 2), 1.0);
        EXPECT_EQ(a.first_light, 1u);
        EXPECT_EQ(b.first_light, 1 + a.count);
        EXPECT_EQ(scene.lights.front().position, glm::dvec3(9, 9, 9));
        EXPECT_EQ(scene.lights.back().position, glm::dvec3(9, 9, 9));
        // Light i of a generator is the same light at any count.
        for (std::size_t i = 0; i < std::min<std::size_t>(a.count, 300); ++i)
            EXPECT_EQ(scene.lights[1 + i].position, original.lights[1 + i].position);
        for (std::size_t i = 0; i < std::min<std::size_t>(b.count, 100); ++i)
            EXPECT_EQ(scene.lights[b.first_light + i].intensity, original.lights[301 + i].intensity);
        // The density-driven range follows the count; the fixed spot range does not.
        if (a.count > 0) {
            const double range = *scene.lights[1].range;
            EXPECT_NEAR(expectedLightsPerPoint(a, range), 8.0, 1e-6);
        }
    }
    Scene twice = original;
    ASSERT_TRUE(rescaleGenerators(twice, 10).has_value());
    ASSERT_TRUE(rescaleGenerators(twice, 402).has_value());
    for (std::size_t i = 0; i < original.lights.size(); ++i)
        EXPECT_EQ(twice.lights[i].position, original.lights[i].position) << "back to the file's counts";
}

TEST(RescaleGenerators, Errors) {
    Scene scene = sceneWithGenerators();
    EXPECT_EQ(rescaleGenerators(scene, 1).error().message,
              "test: cannot rescale to 1 lights: the scene's 2 single lights alone are more");
    EXPECT_EQ(rescaleGenerators(scene, kMaxLights + 1).error().code, ExitCode::BadInput);
    Scene none;
    none.source = "plain.json";
    EXPECT_EQ(rescaleGenerators(none, 10).error().message,
              "plain.json: the scene has no light generators to rescale");
}

}  // namespace
}  // namespace gbr
