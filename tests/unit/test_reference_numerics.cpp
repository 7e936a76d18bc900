// The numerics of SPEC 4.1 and 4.3 in the reference: 1 - cos and (1 - v)^e against long double
// (x86's 64-bit mantissa: an independent, 2000x finer yardstick), narrow cones and exponents
// 1e4 in rendered pixels against closed forms, the on-the-point rule on both sides of its
// threshold, and overflow that saturates without touching zero factors or other channels.
#include "reference/shading.h"
#include "reference_plane_scene.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

using namespace gbr;
using namespace gbr::test;

namespace {

// Long double closed forms. Inputs are doubles, so these are exact to ~1e-19 relative on top
// of the double rounding of the inputs themselves.
long double powCosL(long double phi, long double e) { return std::pow(std::cos(phi), e); }

// spot() of reference_plane_scene.h (2 m above the origin, axis tilted by alpha, D = 1, seen
// along -n at cos_phi = cos(alpha)) with an exponent.
Light tiltedSpot(double alpha, double cutoff_deg, double exponent) {
    Light l = spot(alpha, cutoff_deg);
    l.exponent = exponent;
    return l;
}

void expectRel(const glm::dvec3& got, const glm::dvec3& expected, double rel, const char* what) {
    for (int c = 0; c < 3; ++c) {
        if (expected[c] == 0.0)
            EXPECT_EQ(got[c], 0.0) << what << " channel " << c;
        else
            EXPECT_NEAR(got[c], expected[c], rel * std::abs(expected[c])) << what << " channel " << c;
    }
}

}  // namespace

TEST(ReferenceNumerics, OneMinusCosBetweenKeepsRelativePrecisionAtTinyAngles) {
    // 1 - dot(a, b) is 0 or 1.1e-16 below phi = 1e-8; |a - b|^2 / 2 keeps ~1e-16 relative.
    for (double phi : {1e-12, 1e-8, 1.745e-5, 1e-3, 0.5, 1.5}) {
        const glm::dvec3 a{std::sin(phi), std::cos(phi), 0.0};
        const long double expected = 2.0L * std::pow(std::sin(0.5L * phi), 2.0L);
        SCOPED_TRACE(phi);
        EXPECT_NEAR(reference::oneMinusCosBetween(a, {0.0, 1.0, 0.0}), double(expected),
                    1e-14 * double(expected));
    }
    // Beyond 90 degrees cos_phi is clamped to 0 (SPEC 4.1): 1 - cos_phi = 1.
    EXPECT_EQ(reference::oneMinusCosBetween({0.0, -1.0, 0.0}, {0.0, 1.0, 0.0}), 1.0);
    EXPECT_EQ(reference::oneMinusCosBetween({1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}), 1.0);
}

TEST(ReferenceNumerics, PowOfOneMinusFollowsLongDoubleAndTheEdgeRules) {
    for (double e : {1.0, 12.0, 1e4, 1e6}) {
        for (double v : {1e-14, 1e-10, 1e-6, 1e-4, 0.01, 0.3, 0.9}) {
            const long double expected = std::exp((long double)e * std::log1p(-(long double)v));
            if (expected < 1e-300L) continue;  // underflows double: nothing to compare
            SCOPED_TRACE(testing::Message() << "e " << e << " v " << v);
            // exp(e log1p(-v)) in double: the rounding of e log1p(-v) times its size
            // (at most ~700 before underflow), ~1e-13 relative.
            EXPECT_NEAR(reference::powOfOneMinus(v, e), double(expected),
                        (1e-15 + 2e-16 * e * v) * double(expected));
        }
    }
    EXPECT_EQ(reference::powOfOneMinus(1.0, 0.0), 1.0);  // 0^0 = 1 (SPEC 4.2)
    EXPECT_EQ(reference::powOfOneMinus(0.7, 0.0), 1.0);
    EXPECT_EQ(reference::powOfOneMinus(1.0, 1e4), 0.0);  // 0^e = 0
    EXPECT_EQ(reference::powOfOneMinus(0.0, 1e30), 1.0);  // 1^e = 1, no inf * 0
}

TEST(ReferenceNumerics, MilliDegreeConeLightsExactlyInside) {
    // A 0.001-degree cone, exponent 1: lit 0.1% inside the edge, exactly dark 0.1% outside.
    const double cutoff = 0.001;
    for (double alpha_deg : {0.0, 0.999e-3, 1.001e-3, 2e-3}) {
        Scene s = planeScene();
        s.lights.push_back(tiltedSpot(alpha_deg * kDeg, cutoff, 1.0));
        const ReferencePixel p = centre(s);
        const double cone = alpha_deg < cutoff ? double(std::cos((long double)(alpha_deg * kDeg))) : 0.0;
        SCOPED_TRACE(alpha_deg);
        expectRel(p.diffuse, kIntensity * cone * 0.6 * kColor, 1e-12, "diffuse");
    }
}

TEST(ReferenceNumerics, ExponentAndShininess1e4MatchLongDouble) {
    // cos_phi^1e4 at phi = 0.3, 0.8 and 1.5 degrees (0.87, 0.38, 0.033 of the peak) and
    // (r.v)^1e4 with the light 0.3 and 1 degree off the mirror direction.
    for (double phi_deg : {0.3, 0.8, 1.5}) {
        Scene s = planeScene();
        s.lights.push_back(tiltedSpot(phi_deg * kDeg, 5.0, 1e4));
        const double cone = double(powCosL(phi_deg * kDeg, 1e4L));
        SCOPED_TRACE(phi_deg);
        // e (1 - cos) ~ 3.4 at most: ~1e-15 relative from double, 1e-12 allowed.
        expectRel(centre(s).diffuse, kIntensity * cone * 0.6 * kColor, 1e-12, "spot cone");
    }
    for (double off_deg : {0.3, 1.0}) {
        Scene s = planeScene();
        s.materials[0].shininess = 1e4;
        const double beta = 30.0 * kDeg;
        // The camera tilted by beta (v = (-sin b, cos b, 0)), a directional light whose
        // mirror direction is off_deg away from v.
        tiltCamera(s, beta);
        const double travel = beta + off_deg * kDeg;
        s.lights.push_back(directional({-std::sin(travel), -std::cos(travel), 0.0}));
        const double spec = double(powCosL(off_deg * kDeg, 1e4L));
        SCOPED_TRACE(off_deg);
        expectRel(centre(s).specular, kIntensity * spec * 0.3 * kSpecColor, 1e-12, "highlight");
    }
}

TEST(ReferenceNumerics, OnThePointRuleHoldsWithinItsThresholdOnly) {
    // The threshold at the origin: 1e-6 (1 + |p - e|) = 6e-6 for the eye 5 m above.
    const double threshold = 1e-6 * (1.0 + 5.0);
    // D(0) = max(0, 1e-8) = 1e-8 for attenuation (0, 0, 1): I / D = 1e8.
    const glm::dvec3 on_point_diffuse = kIntensity * 1e8 * 0.6 * kColor;
    const glm::dvec3 on_point_specular = kIntensity * 1e8 * 0.3 * kSpecColor;  // r = n = v
    struct Case {
        glm::dvec3 offset;
        bool on_point;
    };
    for (Case c : {Case{{0.0, 0.0, 0.0}, true}, Case{{0.9 * threshold, 0.0, 0.0}, true},
                   Case{{0.0, 0.0, -0.9 * threshold}, true},
                   Case{{1.1 * threshold, 0.0, 0.0}, false}}) {
        Scene s = planeScene();
        s.lights.push_back(point(c.offset, {0.0, 0.0, 1.0}));  // in the surface's plane
        const ReferencePixel p = centre(s);
        SCOPED_TRACE(c.offset.x + c.offset.z);
        if (c.on_point) {
            expectRel(p.diffuse, on_point_diffuse, 1e-12, "diffuse");
            expectRel(p.specular, on_point_specular, 1e-12, "specular");
        } else {
            // Off the point, in the plane: dot(-l, n) = 0, no light (SPEC 4.2's gate).
            expectRel(p.diffuse + p.specular, glm::dvec3(0.0), 0.0, "in the plane");
        }
    }
    // A spot on the point shines down -n, so its cone sees cos_phi = dot(-n, axis).
    Scene s = planeScene();
    Light spot = tiltedSpot(10.0 * kDeg, 30.0, 2.0);
    spot.position = {0.5 * threshold, 0.0, 0.0};
    s.lights.push_back(spot);
    expectRel(centre(s).diffuse, kIntensity * std::pow(std::cos(10.0 * kDeg), 2.0) * 0.6 * kColor,
              1e-12, "spot on the point");
}

TEST(ReferenceNumerics, OverflowKeepsZerosExactAndOtherChannels) {
    Scene s = planeScene();
    s.ambient = {0.2, 0.3, 0.4};
    s.materials[0].k_specular = 0.0;  // k = 0 against an overflowing I / D
    // 1e-5 above the point with attenuation (0, 0, 1): I / D = 1e300 / 1e-10 = Inf in double.
    Light hot = point({0.0, 1e-5, 0.0}, {0.0, 0.0, 1.0});
    hot.intensity = {1e300, 0.0, 0.0};
    s.lights.push_back(hot);
    // The same beside it, as a spot pointing away: cone factor 0.
    Light away = tiltedSpot(180.0 * kDeg, 30.0, 1.0);
    away.position = hot.position;
    away.attenuation = hot.attenuation;
    away.intensity = glm::dvec3(1e300);
    s.lights.push_back(away);
    const ReferencePixel p = centre(s);
    const glm::dvec3 ambient = s.ambient * 0.1 * kColor;
    EXPECT_EQ(p.color.r, double(FLT_MAX));  // saturated, not NaN -> 0
    EXPECT_NEAR(p.color.g, ambient.g, 1e-15);  // the other channels keep the ambient exactly
    EXPECT_NEAR(p.color.b, ambient.b, 1e-15);
    EXPECT_EQ(p.specular, glm::dvec3(0.0));  // k_s = 0: exactly zero, never Inf * 0
    EXPECT_TRUE(std::isfinite(p.diffuse.r));  // saturated at the largest double
}
