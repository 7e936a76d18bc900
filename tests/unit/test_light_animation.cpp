// Moving lights (lighting/light_animation.h): each light circles its spawn point; the motion
// is periodic, keeps its radius and height, and depends only on the seed, the light's index
// and the time.
#include "lighting/light_animation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gbr {
namespace {

std::vector<Light> someLights() {
    std::vector<Light> lights;
    for (int i = 0; i < 50; ++i) {
        Light light;
        light.type = i % 10 == 0 ? LightType::Directional : i % 2 ? LightType::Spot : LightType::Point;
        light.position = {i * 0.5, 1.0 + 0.01 * i, -i * 0.25};
        light.intensity = glm::dvec3(0.1 * i);
        light.range = 2.0 + i;
        lights.push_back(light);
    }
    return lights;
}

TEST(LightAnimation, OrbitsAreCirclesOfTheGivenRadiusAroundTheSpawnPoint) {
    const LightOrbits params{0.75, 6.0, 3};
    for (std::size_t i = 0; i < 20; ++i) {
        const glm::dvec3 spawn(i, 2.0, -3.0 * i);
        const Orbit orbit = orbitOf(params, i, spawn);
        for (double t : {0.0, 0.3, 1.7, 5.9, 123.4, -8.0}) {
            const glm::dvec3 p = orbitPosition(orbit, t);
            // 1e-12: the rounding of cos and sin times a radius below 1.
            EXPECT_NEAR(glm::length(p - spawn), 0.75, 1e-12);
            EXPECT_EQ(p.y, spawn.y) << "orbits are horizontal";
        }
    }
}

TEST(LightAnimation, EachLightReturnsAfterItsPeriod) {
    const LightOrbits params{0.5, 8.0, 11};
    double fastest = 1e9, slowest = 0.0;
    int clockwise = 0;
    for (std::size_t i = 0; i < 200; ++i) {
        const Orbit orbit = orbitOf(params, i, glm::dvec3(0.0));
        EXPECT_GE(orbit.period_s, 0.75 * 8.0);
        EXPECT_LE(orbit.period_s, 1.25 * 8.0);
        fastest = std::min(fastest, orbit.period_s);
        slowest = std::max(slowest, orbit.period_s);
        clockwise += orbit.sense < 0.0;
        for (double t : {0.0, 2.5, 1e5}) {
            // 1e-9: fmod is exact, the remaining error is that of the period's product.
            const glm::dvec3 a = orbitPosition(orbit, t), b = orbitPosition(orbit, t + orbit.period_s);
            EXPECT_NEAR(glm::length(a - b), 0.0, 1e-9) << "light " << i << " t " << t;
        }
        // Half a period later it is on the opposite side.
        const glm::dvec3 a = orbitPosition(orbit, 1.0), b = orbitPosition(orbit, 1.0 + 0.5 * orbit.period_s);
        EXPECT_NEAR(glm::length(a - b), 1.0, 1e-9);
    }
    EXPECT_LT(fastest, 6.5) << "periods spread over their range";
    EXPECT_GT(slowest, 9.5);
    EXPECT_GT(clockwise, 60);
    EXPECT_LT(clockwise, 140);
}

TEST(LightAnimation, ReproducibleAndIndependentOfOtherLights) {
    const std::vector<Light> spawn = someLights();
    const LightOrbits params{0.5, 4.0, 42};
    std::vector<Light> a, b, fewer;
    animateLights(spawn, params, 3.25, a);
    animateLights(spawn, params, 3.25, b);
    const std::vector<Light> first_ten(spawn.begin(), spawn.begin() + 10);
    animateLights(first_ten, params, 3.25, fewer);
    ASSERT_EQ(a.size(), spawn.size());
    for (std::size_t i = 0; i < spawn.size(); ++i) {
        EXPECT_EQ(a[i].position, b[i].position);
        if (i < 10) {
            EXPECT_EQ(a[i].position, fewer[i].position) << "light i moves the same at any count";
        }
        EXPECT_EQ(a[i].intensity, spawn[i].intensity);
        EXPECT_EQ(a[i].range, spawn[i].range);
        if (spawn[i].type == LightType::Directional) {
            EXPECT_EQ(a[i].position, spawn[i].position) << "directional lights do not move";
        } else {
            EXPECT_NE(a[i].position, spawn[i].position);
        }
    }
    std::vector<Light> other_seed;
    animateLights(spawn, LightOrbits{0.5, 4.0, 43}, 3.25, other_seed);
    EXPECT_NE(other_seed[1].position, a[1].position);
    // At t = 0 every light sits at its phase angle.
    std::vector<Light> start;
    animateLights(spawn, params, 0.0, start);
    const Orbit orbit = orbitOf(params, 1, spawn[1].position);
    EXPECT_NEAR(start[1].position.x, spawn[1].position.x + 0.5 * std::cos(orbit.phase), 1e-12);
    EXPECT_NEAR(start[1].position.z, spawn[1].position.z + 0.5 * std::sin(orbit.phase), 1e-12);
}

}  // namespace
}  // namespace gbr
