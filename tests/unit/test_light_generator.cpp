// Light generators must be reproducible on every platform (docs/scene-format.md).
#include "scene/light_generator.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace gbr
