// Strategy volumes' proxies (lighting/light_volumes.h): the unit meshes are closed, wound
// outwards and circumscribe the unit sphere and cone, and every point inside a light's padded
// bounds lies inside its proxy with room to spare (random point and spot lights against
// boundsContain, the culler's own point test).
#include "lighting/light_volumes.h"

#include "frame/view.h"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace gbr {
namespace {

using Key = std::tuple<double, double, double>;
Key key(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// Each directed edge appears once and its reverse once: closed, consistently wound.
void expectClosed(const std::vector<glm::dvec3>& mesh, const char* what) {
    ASSERT_EQ(mesh.size() % 3, 0u) << what;
    std::map<std::pair<Key, Key>, int> edges;
    for (std::size_t t = 0; t < mesh.size(); t += 3)
        for (int k = 0; k < 3; ++k) ++edges[{key(mesh[t + k]), key(mesh[t + (k + 1) % 3])}];
    for (const auto& [edge, count] : edges) {
        EXPECT_EQ(count, 1) << what << ": an edge used twice in one direction";
        const auto reverse = edges.find({edge.second, edge.first});
        EXPECT_TRUE(reverse != edges.end() && reverse->second == 1) << what << ": an open edge";
    }
}

// Outward unit normal and plane offset of triangle t (n . p <= offset inside).
std::pair<glm::dvec3, double> plane(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    return {n, glm::dot(n, a)};
}

// The smallest distance from p inward to the faces of `mesh` under `model` (< 0: outside).
double depthInside(const std::vector<glm::dvec3>& mesh, const glm::dmat4& model, const glm::dvec3& p) {
    double depth = std::numeric_limits<double>::infinity();
    auto at = [&](std::size_t i) { return glm::dvec3(model * glm::dvec4(mesh[i], 1.0)); };
    for (std::size_t t = 0; t < mesh.size(); t += 3) {
        const auto [n, offset] = plane(at(t), at(t + 1), at(t + 2));
        depth = std::min(depth, offset - glm::dot(n, p));
    }
    return depth;
}

TEST(LightVolumes, UnitProxiesAreClosedAndWoundOutwards) {
    expectClosed(unitSphereProxy(), "sphere");
    expectClosed(unitConeProxy(), "cone");
    // Wound outwards: every face's normal points away from an interior point.
    for (std::size_t t = 0; t < unitSphereProxy().size(); t += 3) {
        const auto& m = unitSphereProxy();
        EXPECT_GT(plane(m[t], m[t + 1], m[t + 2]).second, 0.0) << "sphere face " << t / 3;
    }
    const glm::dvec3 inside_cone(0.0, 0.0, 0.5);
    for (std::size_t t = 0; t < unitConeProxy().size(); t += 3) {
        const auto& m = unitConeProxy();
        const auto [n, offset] = plane(m[t], m[t + 1], m[t + 2]);
        EXPECT_GT(offset - glm::dot(n, inside_cone), 0.0) << "cone face " << t / 3;
    }
}

TEST(LightVolumes, UnitProxiesCircumscribeTheSphereAndTheCone) {
    // Every face plane of the sphere's proxy at distance >= 1 from the centre (rounding: 1e-12).
    double nearest = std::numeric_limits<double>::infinity();
    const auto& sphere = unitSphereProxy();
    for (std::size_t t = 0; t < sphere.size(); t += 3) nearest = std::min(nearest, plane(sphere[t], sphere[t + 1], sphere[t + 2]).second);
    EXPECT_GE(nearest, 1.0 - 1e-12);
    EXPECT_LE(nearest, 1.0 + 1e-12);  // and not looser than needed
    // Points of the true cone's surface (sides and cap rim) at or inside every face of the proxy.
    for (int i = 0; i <= 50; ++i)
        for (int k = 0; k < 97; ++k) {
            const double z = i / 50.0, phi = 2.0 * glm::pi<double>() * k / 97.0;
            const glm::dvec3 p(z * std::cos(phi), z * std::sin(phi), z);
            EXPECT_GE(depthInside(unitConeProxy(), glm::dmat4(1.0), p), -1e-12) << z << " " << phi;
        }
}

TEST(LightVolumes, PointsInsideTheBoundsAreInsideTheProxyWithItsPadding) {
    std::mt19937_64 rng(10);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const glm::dmat4 projection = makeViewSetup(Camera{}, 96, 64).projection;
    int spheres = 0, cones = 0, checked = 0;
    for (int trial = 0; trial < 200; ++trial) {
        Light light;
        light.type = trial % 2 ? LightType::Spot : LightType::Point;
        light.position = glm::dvec3(u(rng), u(rng), u(rng)) * 20.0;
        light.direction = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) + glm::dvec3(0, 0, 1e-3));
        light.intensity = glm::dvec3(0.1 + std::abs(u(rng)));
        light.attenuation = {1.0, std::abs(u(rng)), 1.0 + 4.0 * std::abs(u(rng))};
        light.cutoff_deg = 2.0 + 80.0 * std::abs(u(rng));
        if (trial % 3 == 0) light.range = 0.5 + 3.0 * std::abs(u(rng));
        // Made in shading space, handed over in view space, as the light list does.
        const glm::dvec3 origin(u(rng) * 5.0, u(rng) * 5.0, -10.0 + u(rng));
        const LightBounds bounds = translatedBounds(lightBounds(light, 1e-3, -origin), origin);
        const LightVolume volume = lightVolume(bounds, 7, projection);
        EXPECT_EQ(volume.light, 7u);
        ASSERT_TRUE(volume.shape == VolumeShape::Sphere || volume.shape == VolumeShape::Cone);
        EXPECT_GT(glm::determinant(volume.model), 0.0);  // winding kept
        const auto& mesh = volume.shape == VolumeShape::Sphere ? unitSphereProxy() : unitConeProxy();
        (volume.shape == VolumeShape::Sphere ? spheres : cones)++;
        const double r = bounds.sphere.radius;
        // The padding the proxy keeps beyond the bounds, less a tenth for rounding.
        const double pad = 0.9 * (kVolumeRadiusPad * r + kVolumeDistancePad * (glm::length(bounds.sphere.centre) + r));
        for (int k = 0; k < 400; ++k) {
            const glm::dvec3 p = bounds.sphere.centre + glm::dvec3(u(rng), u(rng), u(rng)) * r;
            if (!boundsContain(bounds, p)) continue;
            ++checked;
            EXPECT_GE(depthInside(mesh, volume.model, p), pad) << "trial " << trial;
        }
    }
    EXPECT_GT(spheres, 50);
    EXPECT_GT(cones, 50);
    EXPECT_GT(checked, 10000);
}

TEST(LightVolumes, DepthStepsFollowTheProjection) {
    // Reversed-Z perspective with an infinite far plane: depth = near / z, so one step of
    // 2^-23 |depth| spans 2^-23 z. Orthographic, infinite far: linear over 1e7 (view.h), so a
    // step spans 1e7 2^-23 = 1.19 m however near.
    Camera camera;
    camera.far = std::numeric_limits<double>::infinity();
    const glm::dmat4 perspective = makeViewSetup(camera, 96, 64).projection;
    for (double z : {0.5, 3.0, 400.0}) EXPECT_NEAR(depthStepAt(perspective, z), z * 0x1.0p-23, 1e-6 * z * 0x1.0p-23) << z;
    camera.projection = Projection::Orthographic;
    const glm::dmat4 ortho = makeViewSetup(camera, 96, 64).projection;
    EXPECT_NEAR(depthStepAt(ortho, 3.0), kOrthoDepth * 0x1.0p-23, 1e-3);
    // The orthographic proxy is padded by those steps: a point 1 m outside a small light's
    // sphere, in front of or behind it, is still inside its proxy.
    Light light;
    light.position = glm::dvec3(0.0, 0.0, -5.0);
    light.intensity = glm::dvec3(0.1);
    light.attenuation = {1.0, 0.0, 100.0};  // reach about 1 m
    const LightBounds bounds = lightBounds(light, 1e-3);
    const LightVolume volume = lightVolume(bounds, 0, ortho);
    ASSERT_EQ(volume.shape, VolumeShape::Sphere);
    const glm::dvec3 behind = bounds.sphere.centre - glm::dvec3(0.0, 0.0, bounds.sphere.radius + 1.0);
    EXPECT_GT(depthInside(unitSphereProxy(), volume.model, behind), 0.0);
}

TEST(LightVolumes, UnboundedAndEmptyLights) {
    Light light;
    light.attenuation = {1.0, 0.0, 0.0};  // never falls off, no range: everywhere
    EXPECT_EQ(lightVolume(lightBounds(light, 1e-3), 0, glm::dmat4(1.0)).shape, VolumeShape::Everywhere);
    light.intensity = glm::dvec3(1e-4);   // below the cutoff even at the light: nothing
    EXPECT_EQ(lightVolume(lightBounds(light, 1e-3), 0, glm::dmat4(1.0)).shape, VolumeShape::None);
    Light directional;
    directional.type = LightType::Directional;
    EXPECT_EQ(lightVolume(lightBounds(directional, 1e-3), 0, glm::dmat4(1.0)).shape, VolumeShape::Everywhere);
}

}  // namespace
}  // namespace gbr
