// The reference renderer's lighting against closed-form values of SPEC 4, computed here from
// the formulas (never by calling engine/reference/shading.h). The reference is the yardstick
// of the GL renderer, so it is held to 1e-12 relative: far below anything float can show,
// far above double rounding of the handful of operations involved.
#include "reference_plane_scene.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <numbers>

using namespace gbr;
using namespace gbr::test;

namespace {

constexpr double kRel = 1e-12;

void expectRel(const glm::dvec3& got, const glm::dvec3& expected, const char* what) {
    for (int c = 0; c < 3; ++c) {
        if (expected[c] == 0.0) {
            EXPECT_EQ(got[c], 0.0) << what << " channel " << c;
        } else {
            EXPECT_NEAR(got[c], expected[c], kRel * std::abs(expected[c]))
                << what << " channel " << c;
        }
    }
}

}  // namespace

TEST(ReferenceShading, DirectionalLightAtKnownAngle) {
    Scene s = planeScene();
    const double theta = 37.0 * kDeg;
    s.lights.push_back(directional({std::sin(theta), -std::cos(theta), 0.0}));
    s.ambient = {0.2, 0.1, 0.05};
    const ReferencePixel p = centre(s);
    const glm::dvec3 diffuse = kIntensity * 0.6 * kColor * std::cos(theta);
    // v = +y, r = (sin theta, cos theta, 0): dot(r, v) = cos theta.
    const glm::dvec3 specular = kIntensity * 0.3 * kSpecColor * std::pow(std::cos(theta), 12.0);
    const glm::dvec3 ambient = s.ambient * 0.1 * kColor;
    expectRel(p.diffuse, diffuse, "diffuse");
    expectRel(p.specular, specular, "specular");
    expectRel(p.ambient, ambient, "ambient");
    expectRel(p.emission, glm::dvec3(0.0), "emission");
    expectRel(p.color, ambient + diffuse + specular, "color");
    EXPECT_EQ(p.alpha, 1.0);
}

TEST(ReferenceShading, PointLightAtKnownDistance) {
    Scene s = planeScene();
    // d = 5, cos = 4/5; D = 0.5 + 0.2 * 5 + 0.1 * 25 = 4.
    s.lights.push_back(point({3.0, 4.0, 0.0}, {0.5, 0.2, 0.1}));
    const ReferencePixel p = centre(s);
    const double d = 5.0;
    const double D = 0.5 + 0.2 * d + 0.1 * d * d;
    expectRel(p.diffuse, kIntensity / D * 0.6 * kColor * 0.8, "diffuse");
    // l = (-0.6, -0.8, 0), r = (-0.6, 0.8, 0), dot(r, v) = 0.8.
    expectRel(p.specular, kIntensity / D * 0.3 * kSpecColor * std::pow(0.8, 12.0), "specular");
    expectRel(p.ambient, glm::dvec3(0.0), "ambient");
}

TEST(ReferenceShading, PointLightDefaultAttenuationIsInverseSquarePlusOne) {
    Scene s = planeScene();
    s.lights.push_back(point({0.0, 3.0, 0.0}, {1.0, 0.0, 1.0}));
    const ReferencePixel p = centre(s);
    expectRel(p.diffuse, kIntensity / 10.0 * 0.6 * kColor, "diffuse");
    expectRel(p.specular, kIntensity / 10.0 * 0.3 * kSpecColor, "specular");
}

TEST(ReferenceShading, SpotExponentInsideAtAndOutsideTheCone) {
    const double cutoff = 30.0;
    struct Case {
        double alpha_deg;
        bool lit;
    };
    for (Case c : {Case{0.0, true}, Case{10.0, true}, Case{cutoff - 1e-6, true},
                   Case{cutoff + 1e-6, false}, Case{45.0, false}, Case{120.0, false}}) {
        Scene s = planeScene();
        Light l = spot(c.alpha_deg * kDeg, cutoff);
        l.exponent = 8.0;
        s.lights.push_back(l);
        const ReferencePixel p = centre(s);
        const double cone = c.lit ? std::pow(std::cos(c.alpha_deg * kDeg), 8.0) : 0.0;
        SCOPED_TRACE(c.alpha_deg);
        // l = -n exactly, so the diffuse cosine and dot(r, v) are both 1; D = 1.
        expectRel(p.diffuse, kIntensity * cone * 0.6 * kColor, "diffuse");
        expectRel(p.specular, kIntensity * cone * 0.3 * kSpecColor, "specular");
    }
}

TEST(ReferenceShading, SpotSmoothConeOfGltf) {
    const double cutoff = 30.0, inner = 20.0;
    // cos(a) - cos(b) = 2 sin((b + a) / 2) sin((b - a) / 2), free of the cancellation that
    // would cost 1e-8 relative at a = b - 1e-6 degrees.
    auto cosDifference = [](double a_deg, double b_deg) {
        return 2.0 * std::sin(0.5 * (b_deg + a_deg) * kDeg) * std::sin(0.5 * (b_deg - a_deg) * kDeg);
    };
    const double t_denominator = cosDifference(inner, cutoff);
    auto smooth = [&](double alpha_deg) {
        const double t = cosDifference(alpha_deg, cutoff) / t_denominator;
        const double clamped = std::clamp(t, 0.0, 1.0);
        return clamped * clamped;
    };
    for (double alpha : {0.0, 15.0, 20.0 - 1e-6, 25.0, 29.0, cutoff - 1e-6}) {
        Scene s = planeScene();
        Light l = spot(alpha * kDeg, cutoff);
        l.inner_deg = inner;
        l.exponent = 50.0;  // ignored when inner_deg is set
        s.lights.push_back(l);
        SCOPED_TRACE(alpha);
        const glm::dvec3 expected = kIntensity * smooth(alpha) * 0.6 * kColor;
        if (alpha < 29.5) {
            expectRel(centre(s).diffuse, expected, "diffuse");
            continue;
        }
        // 1e-6 degrees inside the edge, t = 5e-8 is the difference of two cone cosines (or
        // 1 - cos) of ~0.13 with ~1e-17 rounding each, in any formula: ~2e-9 relative in t
        // (measured), 1e-7 allowed for t^2.
        const glm::dvec3 got = centre(s).diffuse;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k], 1e-7 * expected[k]);
    }
    // Exactly at and beyond the outer cone the smooth falloff is 0 (continuous at the edge).
    for (double alpha : {cutoff, cutoff + 1e-6, 60.0}) {
        Scene s = planeScene();
        Light l = spot(alpha * kDeg, cutoff);
        l.inner_deg = inner;
        s.lights.push_back(l);
        SCOPED_TRACE(alpha);
        const glm::dvec3 got = centre(s).diffuse;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], 0.0, 1e-24);
    }
    // An inner cone within 1e-3 of the outer one in cosine: the denominator is floored at 1e-3.
    Scene s = planeScene();
    Light l = spot(29.995 * kDeg, cutoff);
    l.inner_deg = 29.99;
    s.lights.push_back(l);
    const double t = (std::cos(29.995 * kDeg) - std::cos(cutoff * kDeg)) / 1e-3;
    expectRel(centre(s).diffuse, kIntensity * (t * t) * 0.6 * kColor, "diffuse");
}

TEST(ReferenceShading, RangeWindow) {
    // d = 2 from a light straight above, D = 1.
    struct Case {
        std::optional<double> range;
        double window;
    };
    const double r3 = 2.0 / 3.0;
    for (Case c : {Case{std::nullopt, 1.0}, Case{3.0, 1.0 - r3 * r3 * r3 * r3},
                   Case{100.0, 1.0 - std::pow(0.02, 4.0)}, Case{2.0, 0.0}, Case{1.5, 0.0}}) {
        for (LightType type : {LightType::Point, LightType::Spot}) {
            Scene s = planeScene();
            Light l = type == LightType::Point ? point({0.0, 2.0, 0.0}, {1.0, 0.0, 0.0})
                                               : spot(0.0, 30.0);
            l.range = c.range;
            s.lights.push_back(l);
            SCOPED_TRACE(c.range.value_or(-1.0));
            expectRel(centre(s).diffuse, kIntensity * c.window * 0.6 * kColor, "diffuse");
        }
    }
}

TEST(ReferenceShading, SpecularPeakAtTheMirrorDirection) {
    Scene s = planeScene();
    const double beta = 30.0 * kDeg;
    tiltCamera(s, beta);
    // v = (-sin b, cos b, 0); the light travelling along (-sin b, -cos b, 0) reflects onto v.
    s.lights.push_back(directional({-std::sin(beta), -std::cos(beta), 0.0}));
    const ReferencePixel p = centre(s);
    expectRel(p.specular, kIntensity * 0.3 * kSpecColor, "specular at the peak");
    expectRel(p.diffuse, kIntensity * 0.6 * kColor * std::cos(beta), "diffuse");
    // Turned 10 degrees away from the mirror direction, dot(r, v) = cos(10 deg).
    Scene off = planeScene();
    tiltCamera(off, beta);
    const double turned = beta + 10 * kDeg;
    off.lights.push_back(directional({-std::sin(turned), -std::cos(turned), 0.0}));
    expectRel(centre(off).specular,
              kIntensity * 0.3 * kSpecColor * std::pow(std::cos(10 * kDeg), 12.0),
              "specular off the peak");
}

TEST(ReferenceShading, AmbientAlone) {
    Scene s = planeScene();
    s.ambient = {0.3, 0.2, 0.1};
    const ReferencePixel p = centre(s);
    expectRel(p.color, s.ambient * 0.1 * kColor, "color");
    expectRel(p.ambient, s.ambient * 0.1 * kColor, "ambient");
    expectRel(p.diffuse + p.specular + p.emission, glm::dvec3(0.0), "other terms");
}

TEST(ReferenceShading, EmissionAlone) {
    Scene s = planeScene();
    s.materials[0].emission = {0.25, 0.5, 1.0};
    const ReferencePixel p = centre(s);
    expectRel(p.color, {0.25, 0.5, 1.0}, "color");
    expectRel(p.emission, {0.25, 0.5, 1.0}, "emission");
    expectRel(p.ambient + p.diffuse + p.specular, glm::dvec3(0.0), "other terms");
}

TEST(ReferenceShading, ToonBands) {
    struct Case {
        int bands;
        double cos_theta;
        double shininess;
        double diffuse_band;
        double specular_step;
    };
    // Camera straight down: dot(r, v) = cos theta, so s = cos theta ^ shininess.
    for (Case c : {Case{4, 0.6, 1.0, 0.75, 1.0},            // ceil(2.4)/4; s = 0.6 >= 0.5
                   Case{4, 0.6, 12.0, 0.75, 0.0},           // s = 0.6^12 < 0.5
                   Case{3, 0.5, 1.0, 2.0 / 3.0, 1.0},       // ceil(1.5)/3; s = 0.5 >= 0.5
                   Case{2, 0.95, 1.0, 1.0, 1.0},            // ceil(1.9)/2
                   Case{5, 0.1, 1.0, 0.2, 0.0}}) {          // ceil(0.5)/5
        Scene s = planeScene();
        s.materials[0].model = ShadingModel::Toon;
        s.materials[0].toon_bands = c.bands;
        s.materials[0].shininess = c.shininess;
        const double sin_theta = std::sqrt(1.0 - c.cos_theta * c.cos_theta);
        s.lights.push_back(directional({sin_theta, -c.cos_theta, 0.0}));
        const ReferencePixel p = centre(s);
        SCOPED_TRACE(c.bands);
        expectRel(p.diffuse, kIntensity * 0.6 * kColor * c.diffuse_band, "diffuse");
        expectRel(p.specular, kIntensity * 0.3 * kSpecColor * c.specular_step, "specular");
    }
}

TEST(ReferenceShading, ShininessZeroIsOneEverywhereInFront) {
    // Camera tilted by 60 degrees, light 40 degrees the other way: dot(r, v) = cos(100 deg) < 0.
    const double beta = 60.0 * kDeg, theta = 40.0 * kDeg;
    for (double shininess : {0.0, 12.0}) {
        Scene s = planeScene();
        tiltCamera(s, beta);
        s.materials[0].shininess = shininess;
        s.lights.push_back(directional({std::sin(theta), -std::cos(theta), 0.0}));
        const ReferencePixel p = centre(s);
        SCOPED_TRACE(shininess);
        expectRel(p.specular, kIntensity * 0.3 * kSpecColor * (shininess == 0.0 ? 1.0 : 0.0),
                  "specular");
        expectRel(p.diffuse, kIntensity * 0.6 * kColor * std::cos(theta), "diffuse");
    }
    // A light behind the surface gives nothing, not even x^0 = 1.
    Scene s = planeScene();
    s.materials[0].shininess = 0.0;
    s.lights.push_back(directional({0.0, 1.0, 0.0}));
    const ReferencePixel p = centre(s);
    expectRel(p.diffuse + p.specular, glm::dvec3(0.0), "light from behind");
}

TEST(ReferenceShading, LightExactlyOnTheSurfaceIsFinite) {
    // d = 0: the light shines along -n, D(0) = a (floored at 1e-8).
    for (glm::dvec3 abc : {glm::dvec3(1, 0, 1), glm::dvec3(0, 0, 1), glm::dvec3(0, 3, 0)}) {
        Scene s = planeScene();
        s.lights.push_back(point({0.0, 0.0, 0.0}, abc));
        const ReferencePixel p = centre(s);
        const double D = std::max(abc.x, 1e-8);
        SCOPED_TRACE(abc.x);
        expectRel(p.diffuse, kIntensity / D * 0.6 * kColor, "diffuse");
        expectRel(p.specular, kIntensity / D * 0.3 * kSpecColor, "specular");
    }
    Scene s = planeScene();
    Light l = spot(0.0, 30.0);
    l.position = {0.0, 0.0, 0.0};
    s.lights.push_back(l);
    expectRel(centre(s).diffuse, kIntensity * 0.6 * kColor, "spot on the surface");
}

TEST(ReferenceShading, CutoffDropsWeakLightsAndZeroIsExact) {
    // max(intensity) / D = 1 / 10 at d = 3 with (1, 0, 1).
    Scene s = planeScene();
    s.lights.push_back(point({0.0, 3.0, 0.0}, {1.0, 0.0, 1.0}));
    ReferenceOptions options;
    options.cutoff = 0.11;
    expectRel(centre(s, options).diffuse, glm::dvec3(0.0), "below the cutoff");
    options.cutoff = 0.09;
    expectRel(centre(s, options).diffuse, kIntensity / 10.0 * 0.6 * kColor, "above the cutoff");
    // Far away but never culled with cutoff 0.
    Scene far = planeScene();
    far.lights.push_back(point({0.0, 1e6, 0.0}, {1.0, 0.0, 1.0}));
    expectRel(centre(far).diffuse, kIntensity / (1.0 + 1e12) * 0.6 * kColor, "cutoff 0");
}

TEST(ReferenceShading, ManyLightsSum) {
    Scene s = planeScene();
    const double theta = 20.0 * kDeg;
    s.lights.push_back(point({0.0, 3.0, 0.0}, {1.0, 0.0, 1.0}));
    s.lights.push_back(directional({std::sin(theta), -std::cos(theta), 0.0}, {0.5, 0.5, 0.5}));
    s.lights.push_back(spot(0.0, 30.0));
    const glm::dvec3 diffuse = kIntensity / 10.0 * 0.6 * kColor +
                               glm::dvec3(0.5) * 0.6 * kColor * std::cos(theta) +
                               kIntensity * 0.6 * kColor;
    expectRel(centre(s).diffuse, diffuse, "diffuse");
}

TEST(ReferenceShading, OverflowSaturatesAndZeroNormalsFallBack) {
    Scene s = planeScene();
    // Zero-length vertex normals: the geometric normal (+y, CCW seen from above) is used.
    for (Vertex& v : s.meshes[0].vertices) v.normal = glm::vec3(0.0f);
    const double theta = 37.0 * kDeg;
    s.lights.push_back(directional({std::sin(theta), -std::cos(theta), 0.0}));
    expectRel(centre(s).diffuse, kIntensity * 0.6 * kColor * std::cos(theta),
              "geometric normal");
    // NaN normals fall back the same way.
    for (Vertex& v : s.meshes[0].vertices) v.normal = glm::vec3(std::nanf(""));
    expectRel(centre(s).diffuse, kIntensity * 0.6 * kColor * std::cos(theta), "NaN normals");

    // A light far beyond float range saturates at FLT_MAX, never Inf, never NaN.
    Scene hot = planeScene();
    hot.lights.push_back(directional({0.0, -1.0, 0.0}, glm::dvec3(1e300)));
    hot.lights.push_back(point({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}));
    hot.lights.back().intensity = glm::dvec3(1e300);  // 1e300 / 1e-8 = inf in double
    auto image = renderReference(hot, ReferenceOptions{.threads = 2, .progress = false});
    ASSERT_TRUE(image) << image.error().message;
    for (const ImageChannel& ch : image->channels)
        for (float v : ch.values) ASSERT_TRUE(std::isfinite(v)) << ch.name;
    const ImageChannel& red = image->channels[0];
    EXPECT_EQ(red.values[4 * 9 + 4], FLT_MAX);
}
