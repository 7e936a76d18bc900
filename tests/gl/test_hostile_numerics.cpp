// The hostile scenes of SPEC 4.1 and 4.3 against the CPU reference (SPEC 4.1, 4.3): a 0.001-degree
// spot cone, exponent and shininess 1e4, a 1e38 light next to a surface, and a light exactly
// at a pixel's hit point. Each test prints one "[numerics] ..." line per strategy; those are
// the numbers of docs/accuracy.md, "Hostile numerics". Both images are always checked for NaN
// and Inf (4.3) as well.
#include "support/gl_test_support.h"

#include "lighting/light_list.h"
#include "reference/reference_renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <numbers>
#include <utility>

namespace gbr::test {
namespace {

constexpr LightingStrategy kStrategies[] = {LightingStrategy::Forward, LightingStrategy::DeferredNaive,
                                            LightingStrategy::Volumes};

// GL and reference radiance of one scene, R, G, B per pixel, and where each sees a surface.
struct Pair {
    int width = 0, height = 0;
    std::vector<double> gl, ref;
    std::vector<bool> gl_surface, ref_surface;
    std::size_t nonfinite = 0;  // NaN or Inf values in either image
    std::size_t size() const { return std::size_t(width) * height; }
    bool bothSurface(std::size_t p) const { return gl_surface[p] && ref_surface[p]; }
};

Pair renderBoth(const Scene& scene, LightingStrategy strategy, const ChannelImage& reference) {
    Pair out;
    out.width = scene.image.width;
    out.height = scene.image.height;
    const FrameResult frame = renderOrFail(scene, {.strategy = strategy, .cutoff = 0.0});
    const std::size_t n = out.size();
    if (frame.radiance.pixels.size() != n * 4 || reference.channels.size() < 4) {
        ADD_FAILURE() << "image sizes";
        return out;
    }
    for (std::size_t p = 0; p < n; ++p) {
        for (int c = 0; c < 4; ++c) {
            const float g = frame.radiance.pixels[p * 4 + c];
            const float r = reference.channels[c].values[p];
            out.nonfinite += !std::isfinite(g) + !std::isfinite(r);
            if (c < 3) {
                out.gl.push_back(g);
                out.ref.push_back(r);
            }
        }
        out.gl_surface.push_back(frame.radiance.pixels[p * 4 + 3] > 0.0f);
        out.ref_surface.push_back(reference.channels[3].values[p] > 0.0f);
    }
    return out;
}

ChannelImage referenceOrFail(const Scene& scene) {
    auto image = renderReference(scene, {.cutoff = 0.0, .threads = 2, .progress = false,
                                         .terms = false, .ids = false});
    if (!image) {
        ADD_FAILURE() << image.error().message;
        return {};
    }
    return std::move(*image);
}

// Relative RMSE and the worst relative error over the values whose reference is at least
// `floor` of the peak (below that a relative error says nothing: the value is ~0 in both).
struct RelativeError {
    double rmse = 0.0;
    double worst = 0.0;
    std::size_t values = 0;
};
RelativeError relativeError(const Pair& pair, double floor) {
    double peak = 0.0;
    for (std::size_t i = 0; i < pair.ref.size(); ++i)
        if (pair.bothSurface(i / 3)) peak = std::max(peak, pair.ref[i]);
    double squared = 0.0, ref_squared = 0.0;
    RelativeError e;
    for (std::size_t i = 0; i < pair.ref.size(); ++i) {
        if (!pair.bothSurface(i / 3)) continue;
        const double diff = pair.gl[i] - pair.ref[i];
        squared += diff * diff;
        ref_squared += pair.ref[i] * pair.ref[i];
        if (pair.ref[i] < floor * peak) continue;
        e.worst = std::max(e.worst, std::abs(diff) / pair.ref[i]);
        ++e.values;
    }
    e.rmse = ref_squared > 0.0 ? std::sqrt(squared / ref_squared) : 0.0;
    return e;
}

// A spot light straight above the origin, pointing down.
Light downSpot(double height, double cutoff_deg, double exponent) {
    Light l;
    l.type = LightType::Spot;
    l.position = {0.0, height, 0.0};
    l.direction = {0.0, -1.0, 0.0};
    l.cutoff_deg = cutoff_deg;
    l.exponent = exponent;
    return l;
}

// A floor of half-size `half` at y = 0. Its vertices are where its coordinates are: a floor
// far larger than the view would carry the rounding of its corners into every interpolated
// position (6e-8 of the corner distance), which is not what these tests are about.
void addFloor(Scene& s, double half, int material) {
    addInstance(s, addMesh(s, PrimitiveKind::Plane),
                glm::scale(glm::dmat4(1.0), glm::dvec3(2.0 * half, 1.0, 2.0 * half)), material);
}

// A Phong material of colour (0.5, 0.6, 0.7) with the given coefficients.
Material phong(double k_ambient, double k_diffuse, double k_specular, double shininess) {
    Material m;
    m.name = "phong";
    m.color = {0.5, 0.6, 0.7};
    m.k_ambient = k_ambient;
    m.k_diffuse = k_diffuse;
    m.k_specular = k_specular;
    m.shininess = shininess;
    return m;
}

// ---------------------------------------------------------------------------------------
// What the light list hands the shader (plain data, no GL): the cone as 1 - cos computed in
// double, against long double (2 sin^2(theta / 2), exact to ~1e-19), and intensities beyond
// float range as FLT_MAX, never Inf.
TEST(HostileNumerics, LightListCarriesOneMinusCosAndFiniteIntensities) {
    std::vector<Light> lights;
    for (double cutoff : {0.001, 0.014, 1.0, 30.0, 59.9, 60.0, 75.0, 90.0}) {
        Light l = downSpot(1.0, cutoff, 1.0);
        l.inner_deg = cutoff / 2.0;
        lights.push_back(l);
    }
    lights.back().intensity = glm::dvec3(1e300, 0.0, 1e39);
    const ViewFrustum everything{};  // no planes: nothing is culled
    const LightList list = buildLightList(lights, glm::dmat4(1.0), everything, 0.0, false);
    ASSERT_EQ(list.lights.size(), lights.size());
    for (std::size_t i = 0; i < lights.size(); ++i) {
        for (auto [deg, packed] : {std::pair{lights[i].cutoff_deg, list.lights[i].direction_one_minus_cos_cutoff.w},
                                   std::pair{*lights[i].inner_deg, list.lights[i].attenuation_one_minus_cos_inner.w}}) {
            const long double half = 0.5L * deg * std::numbers::pi_v<long double> / 180.0L;
            const float expected = float(2.0L * std::sin(half) * std::sin(half));
            SCOPED_TRACE(deg);
            // Double then float: within one float rounding of the exact value.
            EXPECT_NEAR(packed, expected, 6e-8f * expected);
            EXPECT_GT(packed, 0.0f);  // float(cos) would make it 0 below 0.014 degrees
        }
    }
    EXPECT_EQ(list.lights.back().direction_one_minus_cos_cutoff.w, 1.0f);  // 90 degrees
    const glm::vec4 hot = list.lights.back().intensity_exponent;
    EXPECT_EQ(hot.r, FLT_MAX);
    EXPECT_EQ(hot.g, 0.0f);
    EXPECT_EQ(hot.b, FLT_MAX);
}

// ---------------------------------------------------------------------------------------
// A 0.001-degree spot seen through a long lens. float(cos(0.001 deg)) is 1.0f, and so is
// dot(l, axis) within ~0.02 degrees of the axis: comparing cosines lit a cone ~14x wider
// (here: every pixel). 1 - cos from |l - axis|^2 / 2 resolves the cone edge to the relative
// precision of l.
TEST(HostileNumerics, NarrowSpotConeLightsTheReferencePixels) {
    Scene s = emptyScene(160, 160);
    addFloor(s, 1e-3, addMaterial(s, matteMaterial({0.8, 0.8, 0.8})));
    s.lights.push_back(downSpot(10.0, 0.001, 0.0));
    // Straight down from 5 m (up = -z keeps the view matrix exact), 8e-4 m of floor across
    // the image: the cone's disc, radius 10 m x tan(0.001 deg) = 1.75e-4 m, is 35 px wide.
    s.camera.position = {0.0, 5.0, 0.0};
    s.camera.forward = {0.0, -1.0, 0.0};
    s.camera.up = {0.0, 0.0, -1.0};
    s.camera.fov_y_deg = 2.0 * glm::degrees(std::atan(4e-4 / 5.0));
    s.camera.near = 1.0;
    s.camera.far = 10.0;
    const ChannelImage reference = referenceOrFail(s);
    for (LightingStrategy strategy : kStrategies) {
        const Pair pair = renderBoth(s, strategy, reference);
        EXPECT_EQ(pair.nonfinite, 0u);
        std::size_t lit_gl = 0, lit_ref = 0, differ = 0, covered = 0;
        for (std::size_t p = 0; p < pair.size(); ++p) {
            covered += pair.bothSurface(p);
            const bool g = pair.gl[3 * p] > 0.0, r = pair.ref[3 * p] > 0.0;
            lit_gl += g;
            lit_ref += r;
            differ += g != r;
        }
        std::printf("[numerics] narrow-cone %-7s %-14s lit gl %zu  lit reference %zu  differ %zu"
                    "  of %zu\n",
                    backendUnderTestName().c_str(), strategyName(strategy), lit_gl, lit_ref,
                    differ, pair.size());
        EXPECT_EQ(covered, pair.size());
        // pi 35^2 ~ 3850 pixels; the check that the disc is there at all.
        EXPECT_GT(lit_ref, 3500u);
        EXPECT_LT(lit_ref, 4200u);
        // Only a pixel centre within the rounding of l (~1e-7 relative, 3e-6 px here) of the
        // cone's edge may flip: about 1e-5 of the ~220 edge pixels. 2 allows for a marginal one.
        EXPECT_LE(differ, 2u) << strategyName(strategy);
    }
}

// ---------------------------------------------------------------------------------------
// Powers of 1e4. pow(x, e) multiplied the rounding of x (3e-8 absolute near 1) by e: ~3e-4
// relative. exp(e log1p(-(1 - x))), with 1 - x from |a - b|^2 / 2 of the two unit vectors, is
// off by about e (1 - x) times their relative rounding (~1e-7 rad from the interpolated
// normal and position): ~1e-5 where the power is 1e-3 of its peak (e (1 - x) = 7), less
// towards the peak. Bounds: relative RMSE 1e-5 (the untextured bound of
// test_accuracy.cpp), worst value 1e-4 (where pow(x, 1e4) amplifies the rounding of x:
// ten times the ~1e-5 estimated), over the values at least 1e-3 of the peak.
void expectPowerKeepsFloatPrecision(const char* label, const Scene& s) {
    const ChannelImage reference = referenceOrFail(s);
    for (LightingStrategy strategy : kStrategies) {
        const Pair pair = renderBoth(s, strategy, reference);
        EXPECT_EQ(pair.nonfinite, 0u);
        const RelativeError e = relativeError(pair, 1e-3);
        std::printf("[numerics] %s %-7s %-14s rel_rmse %.3e  worst rel (ref >= 1e-3 peak) %.3e"
                    "  over %zu values\n",
                    label, backendUnderTestName().c_str(), strategyName(strategy), e.rmse,
                    e.worst, e.values);
        EXPECT_GT(e.values, 3000u) << "the power must fill the view";
        EXPECT_LE(e.rmse, 1e-5) << strategyName(strategy);
        EXPECT_LE(e.worst, 1e-4) << strategyName(strategy);
    }
}

// cos_phi^1e4: a spot of exponent 1e4 (falling to 1/e at 0.81 degrees) seen from a tilted
// camera; 1 - cos_phi = |l - axis|^2 / 2.
TEST(HostileNumerics, SpotExponent1e4KeepsFloatPrecision) {
    Scene s = emptyScene(96, 96);
    addFloor(s, 0.2, addMaterial(s, matteMaterial({0.8, 0.7, 0.6})));
    s.lights.push_back(downSpot(2.0, 5.0, 1e4));
    lookAt(s, {0.3, 3.0, 0.4}, {0.0, 0.0, 0.0});
    s.camera.fov_y_deg = 3.5;
    expectPowerKeepsFloatPrecision("exponent-1e4", s);
}

// (r.v)^1e4: a highlight of shininess 1e4 filling a narrow view (3 degrees) around the mirror
// direction of a directional light; 1 - r.v = |r - v|^2 / 2.
TEST(HostileNumerics, Shininess1e4KeepsFloatPrecision) {
    Scene s = emptyScene(96, 96);
    addFloor(s, 0.5, addMaterial(s, phong(0.0, 0.1, 0.9, 1e4)));
    const double a = glm::radians(30.0);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {std::sin(a), -std::cos(a), 0.0};
    s.lights.push_back(sun);
    // The eye on the mirror ray through the origin, looking back along it.
    lookAt(s, glm::dvec3(std::sin(a), std::cos(a), 0.0) * 3.0, {0.0, 0.0, 0.0});
    s.camera.fov_y_deg = 3.0;
    expectPowerKeepsFloatPrecision("shininess-1e4", s);
}

// ---------------------------------------------------------------------------------------
// A 1e38 red light 5 cm above a floor with attenuation (0, 0, 1): I / D reaches 4e40, beyond
// float range. Before, that inf met a zero specular factor (r.v <= 0, or the gate) and became
// NaN, which the output guard turned into 0: black pixels, ambient and the other lights lost.
// Beside it a 1e38 spot pointing away from the floor (cone factor 0 everywhere, I / D
// overflowing near it) and an ordinary directional light in green and blue.
Scene overflowScene() {
    Scene s = emptyScene(96, 64);
    addFloor(s, 2.0, addMaterial(s, phong(0.1, 0.6, 0.3, 20.0)));
    s.ambient = {0.2, 0.2, 0.2};
    // Close enough that the saturated disc (radius ~0.1 m) covers a few hundred pixels.
    lookAt(s, {-0.3, 0.8, 1.4}, {-0.3, 0.0, 0.2});
    Light hot;
    hot.type = LightType::Point;
    hot.position = {-0.3, 0.05, 0.2};
    hot.attenuation = {0.0, 0.0, 1.0};
    hot.intensity = {1e38, 0.0, 0.0};
    s.lights.push_back(hot);
    Light away = downSpot(0.02, 30.0, 1.0);
    away.position = {0.0, 0.02, 0.2};
    away.direction = {0.0, 1.0, 0.0};
    away.attenuation = {0.0, 0.0, 1.0};
    away.intensity = glm::dvec3(1e38);
    s.lights.push_back(away);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(0.3, -1.0, -0.2));
    sun.intensity = {0.0, 0.5, 0.3};
    s.lights.push_back(sun);
    return s;
}

TEST(HostileNumerics, OverflowSaturatesWithoutWipingThePixel) {
    const Scene s = overflowScene();
    const ChannelImage reference = referenceOrFail(s);
    for (LightingStrategy strategy : kStrategies) {
        const Pair pair = renderBoth(s, strategy, reference);
        EXPECT_EQ(pair.nonfinite, 0u);
        std::size_t darker = 0, saturated_ref = 0, saturated_both = 0, compared = 0;
        double worst = 0.0;
        for (std::size_t i = 0; i < pair.ref.size(); ++i) {
            if (!pair.bothSurface(i / 3)) continue;
            ++compared;
            const double g = pair.gl[i], r = pair.ref[i];
            // The reference saturates at FLT_MAX too (it writes float), so FLT_MAX there
            // means "at least FLT_MAX" and GL must be exactly FLT_MAX.
            if (r == double(FLT_MAX)) {
                ++saturated_ref;
                saturated_both += g == double(FLT_MAX);
                continue;
            }
            darker += g < r * (1.0 - 1e-3);
            worst = std::max(worst, std::abs(g - r) / r);
        }
        std::printf("[numerics] overflow %-7s %-14s darker than reference %zu  saturated "
                    "reference %zu gl %zu  worst rel elsewhere %.3e  of %zu values\n",
                    backendUnderTestName().c_str(), strategyName(strategy), darker,
                    saturated_ref, saturated_both, worst, compared);
        EXPECT_GT(saturated_ref, 10u) << "the scene must overflow somewhere";
        EXPECT_EQ(saturated_both, saturated_ref) << strategyName(strategy);
        EXPECT_EQ(darker, 0u) << strategyName(strategy);
        // Everywhere else float against double, with the light 5 cm above the floor: far
        // from it the light grazes the floor, and f = h / d takes the rounding of the
        // view-space positions (~2e-7 m at 1.5 m from the eye) relative to h = 0.05 m, ~4e-6
        // (measured worst 1.4e-5; 8e-5 with h = 1 cm). The bound for 1/d^2 next to a light
        // on a surface: 1e-4, seven times the measured worst.
        EXPECT_LE(worst, 1e-4) << strategyName(strategy);
    }
}

// An intensity beyond float range (1e300 here) cannot reach the shader as a float: the light
// list packs it as FLT_MAX instead of +Inf (an Inf would meet the zero green channel of the
// colour as inf * 0). The GL pixel is then FLT_MAX x its factors, k_d C f = 0.3 and 0.42
// here, while the double reference saturates at FLT_MAX: the one place where GL is darker
// than the reference, because the input itself, not an intermediate result, is beyond float.
TEST(HostileNumerics, IntensityBeyondFloatRangeIsCarriedAsFltMax) {
    Scene s = emptyScene(32, 24);
    addFloor(s, 2.0, addMaterial(s, matteMaterial({0.5, 0.0, 0.7})));
    lookAt(s, {0.0, 2.0, 3.0}, {0.0, 0.0, 0.0});
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {0.0, -1.0, 0.0};
    sun.intensity = glm::dvec3(1e300);
    s.lights.push_back(sun);
    const ChannelImage reference = referenceOrFail(s);
    const double expected[3] = {double(FLT_MAX) * 0.6 * 0.5, 0.0, double(FLT_MAX) * 0.6 * 0.7};
    for (LightingStrategy strategy : kStrategies) {
        const Pair pair = renderBoth(s, strategy, reference);
        EXPECT_EQ(pair.nonfinite, 0u);
        std::size_t checked = 0;
        for (std::size_t p = 0; p < pair.size(); ++p) {
            if (!pair.bothSurface(p)) continue;
            ++checked;
            ASSERT_EQ(pair.ref[3 * p + 0], double(FLT_MAX));
            ASSERT_EQ(pair.gl[3 * p + 1], 0.0) << strategyName(strategy);
            // float rounding of k_d C f (f = 1: the light falls straight down): 1e-6.
            for (int c : {0, 2})
                ASSERT_NEAR(pair.gl[3 * p + c], expected[c], 1e-6 * expected[c]) << strategyName(strategy);
        }
        EXPECT_GT(checked, 100u);
    }
}

// ---------------------------------------------------------------------------------------
// A point light exactly at the hit point of one pixel's centre, attenuation (0, 0, 1): SPEC
// 4.1 takes it to shine straight onto the point (l = -n) with D = D(0) = 1e-8. Before, GL saw
// d ~ 1e-7 from float rounding (a grazing l in a random direction, D = 1e-8) and the
// reference d ~ 1e-16 (l = -n): completely different pixels.
TEST(HostileNumerics, LightAtAHitPointShinesStraightOntoIt) {
    Scene s = emptyScene(64, 48);
    Material m = phong(0.1, 0.6, 0.3, 16.0);
    m.specular_color = {1.0, 0.9, 0.8};
    addFloor(s, 2.0, addMaterial(s, m));
    s.ambient = {0.1, 0.1, 0.1};
    lookAt(s, {0.0, 2.0, 3.0}, {0.0, 0.0, 0.0});
    const int pi = 21, pj = 30;
    const glm::dvec3 hit = hitPlaneY(pixelRay(s, pi, pj), 0.0);
    Light on_point;
    on_point.type = LightType::Point;
    on_point.position = hit;
    on_point.attenuation = {0.0, 0.0, 1.0};
    on_point.intensity = {1e-6, 1e-6, 1e-6};
    s.lights.push_back(on_point);
    // The closed form of that pixel: l = -n = (0, -1, 0), f = 1, r = n, r.v = v.y; I / D(0)
    // = 1e-6 / 1e-8 = 100.
    const glm::dvec3 v = glm::normalize(s.camera.position - hit);
    const glm::dvec3 expected = s.ambient * 0.1 * m.color +
                                100.0 * (0.6 * m.color + 0.3 * m.specular_color * std::pow(v.y, 16.0));
    const ChannelImage reference = referenceOrFail(s);
    for (LightingStrategy strategy : kStrategies) {
        const Pair pair = renderBoth(s, strategy, reference);
        EXPECT_EQ(pair.nonfinite, 0u);
        const std::size_t p = std::size_t(pj) * s.image.width + pi;
        double pixel_error = 0.0;
        for (int c = 0; c < 3; ++c) {
            // The reference in double: to double rounding of a few operations.
            EXPECT_NEAR(pair.ref[3 * p + c], expected[c], 1e-6 * expected[c]);
            pixel_error = std::max(pixel_error, std::abs(pair.gl[3 * p + c] - expected[c]) / expected[c]);
        }
        // Elsewhere 1/d^2 next to a light lying on the surface: d is a few mm at the
        // neighbouring pixels, and the error of d (float positions, ~2e-7 m at 3.6 m from the
        // eye) is ~1e-4 of it there: the bound 1e-4 for 1/d^2 next to a light on a surface.
        const RelativeError e = relativeError(pair, 0.0);
        double worst_elsewhere = 0.0;
        for (std::size_t i = 0; i < pair.ref.size(); ++i) {
            if (i / 3 == p || !pair.bothSurface(i / 3) || pair.ref[i] <= 0.0) continue;
            worst_elsewhere = std::max(worst_elsewhere, std::abs(pair.gl[i] - pair.ref[i]) / pair.ref[i]);
        }
        std::printf("[numerics] light-at-hit-point %-7s %-14s pixel gl %.6g reference %.6g "
                    "(rel %.3e)  rel_rmse %.3e  worst rel elsewhere %.3e\n",
                    backendUnderTestName().c_str(), strategyName(strategy), pair.gl[3 * p],
                    pair.ref[3 * p], pixel_error, e.rmse, worst_elsewhere);
        // Float against the closed form: a handful of operations on the colour and v.y^16
        // (16 x the rounding of v, ~1e-7): 1e-5.
        EXPECT_LE(pixel_error, 1e-5) << strategyName(strategy);
        EXPECT_LE(worst_elsewhere, 1e-4) << strategyName(strategy);
    }
}

}  // namespace
}  // namespace gbr::test
