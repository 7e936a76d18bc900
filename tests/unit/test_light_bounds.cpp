// Light bounds (lighting/light_bounds.h): the cutoff radius against its closed form, and the
// padding against a float emulation of the shader's test: wherever the emulated shader lets a
// light through, the true point lies inside the light's bounds.
#include "lighting/light_bounds.h"
#include "lighting/light_list.h"

#include "scene/light_generator.h"
#include "unit/test_view_matrices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gbr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Light pointLight(glm::dvec3 position, glm::dvec3 intensity, glm::dvec3 abc) {
    Light light;
    light.type = LightType::Point;
    light.position = position;
    light.intensity = intensity;
    light.attenuation = abc;
    return light;
}

TEST(LightReach, SolvesTheCutoffRadiusOfSpec44) {
    // (1, 0, 1), peak 1, EPS 1e-3: 1 + d^2 = 1000.
    EXPECT_NEAR(lightReach(pointLight({}, {1, 0.5, 0.2}, {1, 0, 1}), 1e-3), std::sqrt(999.0), 1e-12);
    // Linear only: 2 + 0.5 d = 4 / 0.01.
    EXPECT_NEAR(lightReach(pointLight({}, {4, 4, 4}, {2, 0.5, 0}), 0.01), (400.0 - 2.0) / 0.5, 1e-9);
    // A large linear term beside a tiny quadratic one: the stable root, not 0 from cancellation.
    const double d = lightReach(pointLight({}, {1, 1, 1}, {1, 1e8, 1e-12}), 1e-3);
    EXPECT_NEAR(d, 999.0 / 1e8, 1e-15);
    // Inverse square with a = 0: d = sqrt(peak / (c EPS)).
    EXPECT_NEAR(lightReach(pointLight({}, {2, 2, 2}, {0, 0, 0.5}), 1e-3), std::sqrt(4000.0), 1e-9);
}

TEST(LightReach, EdgeCases) {
    Light light = pointLight({}, {1, 1, 1}, {1, 0, 1});
    EXPECT_EQ(lightReach(light, 0.0), kInf) << "EPS 0 is exact: no cutoff";
    light.range = 3.0;
    EXPECT_EQ(lightReach(light, 0.0), 3.0);
    EXPECT_EQ(lightReach(light, 1e-3), 3.0) << "range caps the cutoff radius";
    light.range.reset();
    EXPECT_EQ(lightReach(pointLight({}, {1, 1, 1}, {1, 0, 0}), 1e-3), kInf) << "no falloff";
    EXPECT_EQ(lightReach(pointLight({}, {1e-4, 0, 0}, {1, 0, 1}), 1e-3), 0.0) << "below EPS at d = 0";
    EXPECT_EQ(lightReach(pointLight({}, {0, 0, 0}, {0, 0, 1}), 1e-3), 0.0) << "zero intensity";
    EXPECT_EQ(lightReach(pointLight({}, {1e300, 1, 1}, {1, 0, 1}), 1e-300), kInf) << "overflow";
    Light sun;
    sun.type = LightType::Directional;
    EXPECT_EQ(lightReach(sun, 1e-3), kInf);
}

TEST(LightBounds, PaddingIsTinyAndOnTheSafeSide) {
    for (double distance : {0.0, 1.0, 1e4}) {
        const Light light = pointLight({0, 0, -distance}, {1, 1, 1}, {1, 0, 1});
        const LightBounds b = lightBounds(light, 1e-3);
        const double exact = lightReach(light, 1e-3);
        EXPECT_GT(b.reach, exact);
        // Relative padding a few 1e-6 of the reach plus of the distance from the origin.
        EXPECT_LT(b.reach, exact * (1.0 + 1e-5) + 1e-5 * (1.0 + distance));
        EXPECT_EQ(b.sphere.radius, b.reach);
        EXPECT_TRUE(b.bounded());
    }
}

TEST(LightBounds, DirectionalZeroAndBelowCutoffLights) {
    Light sun;
    sun.type = LightType::Directional;
    EXPECT_FALSE(lightBounds(sun, 1e-3).bounded());
    const LightBounds dark = lightBounds(pointLight({}, {0, 0, 0}, {1, 0, 1}), 0.0);
    EXPECT_TRUE(dark.reaches_nothing) << "zero intensity adds nothing even with EPS 0";
    EXPECT_FALSE(dark.bounded());
    EXPECT_TRUE(lightBounds(pointLight({}, {1e-4, 0, 0}, {1, 0, 1}), 1e-3).reaches_nothing);
    // Just at the cutoff the light must stay: the shader may round its way above EPS.
    EXPECT_FALSE(lightBounds(pointLight({}, {1e-3, 0, 0}, {1, 0, 1}), 1e-3).reaches_nothing);
    EXPECT_EQ(lightBounds(pointLight({}, {1, 1, 1}, {1, 0, 1}), 0.0).reach, kInf);
}

// The spot's sphere holds the whole padded sector (the cone sampled densely, rim included).
TEST(LightBounds, SpotSphereHoldsItsCone) {
    for (double cutoff : {0.001, 5.0, 30.0, 44.9, 45.0, 60.0, 88.0, 90.0}) {
        Light spot = pointLight({1, 2, -3}, {1, 1, 1}, {1, 0, 1});
        spot.type = LightType::Spot;
        spot.cutoff_deg = cutoff;
        spot.direction = glm::normalize(glm::dvec3(0.3, -1.0, 0.2));
        const LightBounds b = lightBounds(spot, 1e-3);
        const double reach = lightReach(spot, 1e-3);
        EXPECT_LE(b.sphere.radius, b.reach + 1e-12) << cutoff;
        const glm::dvec3 u = glm::normalize(glm::cross(spot.direction, glm::dvec3(1, 0, 0)));
        const glm::dvec3 v = glm::cross(spot.direction, u);
        const double angle = glm::radians(cutoff);
        for (int i = 0; i <= 20; ++i) {
            for (int j = 0; j < 24; ++j) {
                const double a = angle * i / 20.0, phi = 6.283185307179586 * j / 24.0;
                const glm::dvec3 dir = std::cos(a) * spot.direction +
                                       std::sin(a) * (std::cos(phi) * u + std::sin(phi) * v);
                for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
                    const glm::dvec3 p = spot.position + dir * (t * reach);
                    EXPECT_TRUE(boundsContain(b, p)) << "cutoff " << cutoff << " a " << a << " t " << t;
                }
            }
        }
    }
}

// GLSL's addLocalLight and spotCone in float, with `coincident_rule` selecting SPEC 4.1's
// rule for a light on the shaded point (l = -n, D = D(0) within 1e-6 (1 + |p - eye|)) instead
// of a d^2 > 1e-30 test. `normal` is what l = -n uses. Positions are in the space the shader
// lights in, whose origin need not be the eye (shading space, frame/shading_origin.h).
bool shaderLetsThrough(const Light& light, const glm::vec3& p, const glm::vec3& normal,
                       float eps, bool coincident_rule, const glm::vec3& eye) {
    const glm::vec3 position(light.position);
    const glm::vec3 abc(light.attenuation);
    const glm::vec3 intensity(light.intensity);
    const glm::vec3 from_light = p - position;
    float d = glm::length(from_light);
    bool on_point = d * d <= 1e-30f;
    if (coincident_rule && d <= 1e-6f * (1.0f + glm::length(p - eye))) on_point = true;
    const float d_falloff = on_point && coincident_rule ? 0.0f : d;
    const float falloff = 1.0f / std::max(abc.x + abc.y * d_falloff + abc.z * d_falloff * d_falloff, 1e-8f);
    if (falloff * std::max(intensity.r, std::max(intensity.g, intensity.b)) < eps) return false;
    const glm::vec3 l = on_point ? -normal : from_light / d;
    if (light.range) {
        const float r = d / float(*light.range);
        const float r2 = r * r;
        if (std::clamp(1.0f - r2 * r2, 0.0f, 1.0f) <= 0.0f) return false;
    }
    if (light.type == LightType::Spot) {
        const glm::vec3 axis(light.direction);
        const float cos_phi = std::max(glm::dot(l, axis), 0.0f);
        if (cos_phi < float(std::cos(glm::radians(light.cutoff_deg)))) return false;
    }
    return true;
}

// A point near the exact boundary of the light's reach or cone, and a float version of it
// perturbed by up to 16 ulps of |p| (the G-buffer's own rounding, within the 32 ulps the
// padding allows for).
struct Probe {
    glm::dvec3 exact;
    glm::vec3 shaded;
};

Probe probeNear(const Light& light, double reach, SplitMix64& random) {
    const auto unit = [&] { return 2.0 * random.nextUnit() - 1.0; };
    glm::dvec3 dir;
    do dir = {unit(), unit(), unit()};
    while (glm::dot(dir, dir) > 1.0 || glm::dot(dir, dir) < 1e-6);
    dir = glm::normalize(dir);
    if (light.type == LightType::Spot && random.nextUnit() < 0.7) {
        // On the cone's edge, give or take a few 1e-7 radians.
        const glm::dvec3 side = glm::normalize(glm::cross(light.direction, dir));
        const double angle = glm::radians(light.cutoff_deg) * (1.0 + 1e-6 * unit()) + 1e-7 * unit();
        dir = std::cos(angle) * light.direction +
              std::sin(angle) * glm::normalize(glm::cross(side, light.direction));
    }
    double distance;
    const double pick = random.nextUnit();
    if (pick < 0.6 && std::isfinite(reach)) distance = reach * (1.0 + 2e-6 * unit());
    else if (pick < 0.8) distance = std::pow(10.0, -8.0 + 7.0 * random.nextUnit());  // near the light
    else distance = (std::isfinite(reach) ? reach : 10.0) * random.nextUnit();
    Probe probe;
    probe.exact = light.position + dir * distance;
    const double scale = glm::length(probe.exact);
    glm::dvec3 jitter{unit(), unit(), unit()};
    probe.shaded = glm::vec3(probe.exact + jitter * (16.0 * 0x1.0p-24 * scale / std::sqrt(3.0)));
    return probe;
}

// EPS 0 without a range: the reach is unbounded, and so must be the bounds, finite numbers
// everywhere (a padded cone's apex would sit infinitely far back and contain nothing).
TEST(LightBounds, UnboundedSpotContainsItsWholeCone) {
    Light spot = pointLight({1, 2, -3}, {1, 1, 1}, {1, 0, 1});
    spot.type = LightType::Spot;
    spot.cutoff_deg = 30.0;
    spot.direction = glm::dvec3(0.0, -1.0, 0.0);
    const LightBounds b = lightBounds(spot, 0.0);
    EXPECT_TRUE(std::isinf(b.reach));
    EXPECT_TRUE(std::isinf(b.sphere.radius));
    EXPECT_FALSE(std::isnan(b.sphere.centre.x + b.sphere.centre.y + b.sphere.centre.z));
    for (double d : {0.5, 10.0, 1e4})
        EXPECT_TRUE(boundsContain(b, spot.position + d * glm::normalize(glm::dvec3(0.2, -1.0, 0.1)))) << d;
}

// Random lights for the bounds' properties: points and spots, 1 m .. 10 km from the eye,
// every falloff, narrow and wide cones, with and without range, EPS 0 and 1e-3. Every third
// light sits in shading space: within a few metres of the space's origin with the eye 1 m ..
// 10 km away from it (a long lens), so the float rounding is small but SPEC 4.1's
// on-the-point tolerance, 1e-6 (1 + |p - eye|), is not.
struct RandomLight {
    Light light;
    glm::dvec3 eye{0.0};
    double eps = 1e-3;
};

RandomLight randomLight(int n, SplitMix64& random) {
    RandomLight r;
    Light& light = r.light;
    light.type = n % 2 ? LightType::Spot : LightType::Point;
    const double far_away = std::pow(10.0, 4.0 * random.nextUnit());
    light.position = glm::dvec3(random.nextUnit() - 0.5, random.nextUnit() - 0.5, -1.0) * far_away;
    if (n % 3 == 2) {
        r.eye = glm::dvec3(0.0, 0.0, far_away);
        light.position *= 3.0 / far_away;
    }
    light.intensity = {random.nextUnit() * 10.0, random.nextUnit(), random.nextUnit()};
    const int falloff = n % 4;
    light.attenuation = falloff == 0 ? glm::dvec3(1, 0, 1)
                      : falloff == 1 ? glm::dvec3(0, 0, 1)
                      : falloff == 2 ? glm::dvec3(0.5, 2.0, 0.0)
                                     : glm::dvec3(1, 0, 0);  // no falloff: range or nothing
    if (n % 3 == 0 || falloff == 3) light.range = 0.01 + 20.0 * random.nextUnit();
    light.direction = glm::normalize(glm::dvec3(random.nextUnit() - 0.5, -1.0, random.nextUnit() - 0.5));
    light.cutoff_deg = n % 5 == 0 ? 0.001 : n % 5 == 1 ? 89.999 : 1.0 + 88.0 * random.nextUnit();
    r.eps = n % 7 == 0 ? 0.0 : 1e-3;
    return r;
}

TEST(LightBounds, ShaderNeverLightsOutsideTheBounds) {
    SplitMix64 random(2024);
    std::size_t lit = 0, probes = 0;
    for (int n = 0; n < 400; ++n) {
        const auto [light, eye, eps] = randomLight(n, random);
        const LightBounds bounds = lightBounds(light, eps, eye);
        const double reach = lightReach(light, eps);
        for (int k = 0; k < 500; ++k) {
            const Probe probe = probeNear(light, reach, random);
            // A normal facing along the axis: the worst case for l = -n of a coincident light.
            const glm::vec3 normal = -glm::vec3(light.direction);
            for (bool rule : {false, true}) {
                ++probes;
                if (!shaderLetsThrough(light, probe.shaded, normal, float(eps), rule, glm::vec3(eye))) continue;
                ++lit;
                ASSERT_TRUE(boundsContain(bounds, probe.exact))
                    << "light " << n << " probe " << k << " rule " << rule << " at distance "
                    << glm::length(probe.exact - light.position) << " of reach " << reach
                    << " (padded " << bounds.reach << ")";
            }
        }
    }
    // The probes must exercise both sides of the boundary, or the test proves nothing.
    EXPECT_GT(lit, probes / 5);
    EXPECT_LT(lit, probes * 4 / 5);
}

// The shaders' reach test (shading.glsl insideReach: float dot(p - c, p - c) > w) may skip a
// light only where the shader itself would add exactly nothing, so skipping changes no bit;
// and it must skip nearly everything beyond the reach, or the loops gain nothing.
TEST(LightBounds, ShaderReachTestSkipsOnlyLightsThatAddNothing) {
    SplitMix64 random(7);
    std::size_t skipped = 0, beyond = 0, skipped_beyond = 0;
    for (int n = 0; n < 400; ++n) {
        const auto [light, eye, eps] = randomLight(n, random);
        const LightBounds bounds = lightBounds(light, eps, eye);
        const glm::vec4 sphere = shaderReachSphere(bounds);
        const double reach = lightReach(light, eps);
        for (int k = 0; k < 500; ++k) {
            const Probe probe = probeNear(light, reach, random);
            const glm::vec3 v = probe.shaded - glm::vec3(sphere);
            const bool skip = !(glm::dot(v, v) <= sphere.w);
            // Clearly outside the padded sphere: beyond 1e-5 of its radius and of |centre|.
            const double radius = bounds.sphere.radius, centre = glm::length(bounds.sphere.centre);
            const bool far = std::isfinite(radius) && radius >= 0.0 &&
                             glm::length(probe.exact - bounds.sphere.centre) > (radius + 1e-5 * centre) * (1.0 + 1e-5);
            beyond += far;
            skipped_beyond += far && skip;
            if (!skip) continue;
            ++skipped;
            const glm::vec3 normal = -glm::vec3(light.direction);
            for (bool rule : {false, true})
                ASSERT_FALSE(shaderLetsThrough(light, probe.shaded, normal, float(eps), rule, glm::vec3(eye)))
                    << "light " << n << " probe " << k << " skipped at distance "
                    << glm::length(probe.exact - light.position) << " of reach " << reach;
        }
    }
    // Of the 200,000 probes, most lie near the boundary or inside; thousands beyond it.
    EXPECT_GT(skipped, std::size_t(10000));
    ASSERT_GT(beyond, std::size_t(1000));
    EXPECT_EQ(skipped_beyond, beyond);
}

// The light list carries each kept light's bounds, in view space and in the list's order,
// and culls against the frustum with them (a spot by its cone's sphere, not its whole reach).
TEST(LightList, KeepsViewSpaceBoundsBesideTheLights) {
    Camera camera;
    camera.position = {0, 0, 10};
    camera.forward = {0, 0, -1};
    const glm::dmat4 view = test::viewMatrix(camera);
    const ViewFrustum frustum = frustumFromProjection(test::perspective(60.0, 1.0, 0.1, 100.0));
    std::vector<Light> lights;
    Light sun;
    sun.type = LightType::Directional;
    Light point = pointLight({1, 2, 0}, {1, 1, 1}, {1, 0, 1});
    point.range = 3.0;
    Light spot = point;
    spot.type = LightType::Spot;
    spot.direction = {0, -1, 0};
    spot.cutoff_deg = 10.0;
    spot.range = 8.0;
    // Beside the view, shining away from it: its reach sphere (radius 8) touches the frustum,
    // the sphere around its narrow cone does not.
    Light spot_outside = spot;
    spot_outside.position = {14, 0, 0};
    spot_outside.direction = {1, 0, 0};
    for (const Light& l : {spot, point, sun, spot_outside}) lights.push_back(l);
    const LightList list = buildLightList(lights, view, frustum, 1e-3);
    ASSERT_EQ(list.lights.size(), 3u);
    EXPECT_EQ(list.dropped_outside, 1u);
    ASSERT_EQ(list.bounds.size(), list.lights.size());
    EXPECT_EQ(list.bounds[0].type, LightType::Directional);
    EXPECT_EQ(list.bounds[1].type, LightType::Point);
    EXPECT_EQ(list.bounds[2].type, LightType::Spot);
    for (std::size_t i = 1; i < list.lights.size(); ++i) {
        // 1e-6: the GPU copy is the float rounding of the view-space position (|p| ~ 10).
        EXPECT_NEAR(glm::length(glm::dvec3(list.lights[i].position_range) - list.bounds[i].position), 0.0, 1e-6);
    }
    EXPECT_EQ(list.bounds[1].position, glm::dvec3(1, 2, -10)) << "view space";
    EXPECT_TRUE(list.bounds[2].has_cone);
    EXPECT_EQ(list.bounds[2].cone.axis, glm::dvec3(0, -1, 0));
    EXPECT_LT(list.bounds[2].sphere.radius, 0.6 * list.bounds[2].reach) << "a 10 degree cone's sphere";

    // With a shading origin the GPU copy is in shading space, the bounds stay in view space,
    // and they are the bounds made in shading space moved back (the padding follows the
    // shading space's smaller coordinates, the on-the-point term the distance to the eye).
    const glm::dvec3 origin(0.0, 0.0, -10.0);
    const LightList shaded = buildLightList(lights, view, frustum, 1e-3, false, origin);
    ASSERT_EQ(shaded.lights.size(), 3u);
    EXPECT_EQ(glm::dvec3(glm::vec3(shaded.lights[1].position_range)), glm::dvec3(1, 2, 0)) << "shading space";
    EXPECT_EQ(shaded.bounds[1].position, glm::dvec3(1, 2, -10)) << "view space";
    Light in_shading = point;
    in_shading.position = {1, 2, 0};
    const LightBounds made = lightBounds(in_shading, 1e-3, -origin);
    EXPECT_EQ(shaded.bounds[1].reach, made.reach);
    EXPECT_LT(shaded.bounds[1].reach, list.bounds[1].reach) << "|L| is 2.2 instead of 10.2";
    EXPECT_EQ(shaded.bounds[2].cone.apex - origin, lightBounds([&] {
                  Light s = spot;
                  s.position = {1, 2, 0};
                  return s;
              }(), 1e-3, -origin).cone.apex);
}

}  // namespace
}  // namespace gbr
