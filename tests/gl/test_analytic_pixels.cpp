// Rendered pixels against closed-form values of SPEC 4, computed here from the formulas and
// the camera definition alone (not from the renderer's code).
//
// Tolerance: the GPU shades in 32-bit float. Each term is a handful of float operations on
// inputs rounded to float (positions interpolated by the rasteriser, normals normalised in
// float), each good to ~1e-7 relative; 1e-5 relative leaves a 100x margin for that chain
// while still catching any wrong factor. Specular terms raise r.v to the shininess n, which
// multiplies the relative error of r.v by n: for them the bound is n * 1e-5.
#include "support/gl_test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <functional>

namespace gbr::test {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr double kRelTol = 1e-5;

// A 100 m floor at y = 0 seen from above at 45 degrees, and one material on it.
Scene floorScene(const Material& material) {
    Scene s = emptyScene(kWidth, kHeight);
    const int m = addMaterial(s, material);
    const int plane = addMesh(s, PrimitiveKind::Plane, 1);
    addInstance(s, plane, glm::scale(glm::dmat4(1.0), glm::dvec3(100.0, 1.0, 100.0)), m);
    lookAt(s, {0.0, 3.0, 3.0}, {0.0, 0.0, 0.0});
    s.camera.near = 0.1;
    s.camera.far = 1000.0;
    return s;
}

Material matte(glm::dvec3 color) { return matteMaterial(color); }

// Compares every pixel whose ray meets the floor well inside its edges with `expected(p, v)`.
void expectFloorPixels(const Scene& scene, const std::function<glm::dvec3(glm::dvec3 p, glm::dvec3 v)>& expected,
                       double rel_tol, double abs_tol = 1e-7, RenderOptions options = {}) {
    options.cutoff = 0.0;
    const FrameResult frame = renderOrFail(scene, options);
    ASSERT_EQ(frame.radiance.width, kWidth);
    int checked = 0;
    for (int j = 0; j < kHeight; ++j) {
        for (int i = 0; i < kWidth; ++i) {
            const Ray ray = pixelRay(scene, i, j);
            if (ray.direction.y >= -1e-3) continue;
            const glm::dvec3 p = hitPlaneY(ray, 0.0);
            if (std::abs(p.x) > 40.0 || std::abs(p.z) > 40.0) continue;
            const glm::dvec3 want = expected(p, glm::normalize(scene.camera.position - p));
            const glm::vec4 got = pixel(frame.radiance, i, j);
            ASSERT_EQ(got.a, 1.0f) << "pixel " << i << "," << j << " should see the floor";
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(got[c], want[c], abs_tol + rel_tol * std::abs(want[c]))
                    << "pixel " << i << "," << j << " channel " << c;
            ++checked;
        }
    }
    EXPECT_GT(checked, kWidth * kHeight / 3) << "too few floor pixels to mean anything";
}

TEST(AnalyticPixels, DirectionalLightGivesKdTimesColourTimesCosTheta) {
    const glm::dvec3 color(0.5, 0.6, 0.7);
    Scene s = floorScene(matte(color));
    const double theta = glm::radians(35.0);
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::dvec3(std::sin(theta), -std::cos(theta), 0.0);
    light.intensity = glm::dvec3(1.0, 0.5, 2.0);
    s.lights.push_back(light);
    expectFloorPixels(s, [&](glm::dvec3, glm::dvec3) {
        return 0.6 * color * light.intensity * std::cos(theta);
    }, kRelTol);
}

TEST(AnalyticPixels, PointLightFallsOffAsOneOverAPlusBdPlusCdSquared) {
    const glm::dvec3 color(0.8, 0.4, 0.2);
    Scene s = floorScene(matte(color));
    Light light;
    light.type = LightType::Point;
    light.position = glm::dvec3(0.3, 1.5, -0.2);
    light.intensity = glm::dvec3(2.0, 3.0, 1.0);
    light.attenuation = glm::dvec3(1.0, 0.5, 0.25);
    s.lights.push_back(light);
    expectFloorPixels(s, [&](glm::dvec3 p, glm::dvec3) {
        const double d = glm::length(p - light.position);
        const double cos_theta = (light.position.y - p.y) / d;
        return light.intensity / (1.0 + 0.5 * d + 0.25 * d * d) * 0.6 * color * cos_theta;
    }, kRelTol);
}

TEST(AnalyticPixels, RangeWindowFadesToZeroAtRange) {
    const glm::dvec3 color(0.7, 0.7, 0.7);
    Scene s = floorScene(matte(color));
    Light light;
    light.type = LightType::Point;
    light.position = glm::dvec3(0.0, 1.0, 0.0);
    light.attenuation = glm::dvec3(1.0, 0.0, 1.0);
    light.range = 3.0;
    s.lights.push_back(light);
    expectFloorPixels(s, [&](glm::dvec3 p, glm::dvec3) {
        const double d = glm::length(p - light.position);
        const double r = d / 3.0;
        const double window = std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
        return glm::dvec3(1.0) / (1.0 + d * d) * window * 0.6 * color * (1.0 / d);
    }, kRelTol, /*abs_tol: near `range`, 1 - r^4 cancels; bound the error by the unwindowed
                  value (<= 0.42 here) times 1e-5 instead*/ 0.42e-5);
}

// Spot lights: pixels inside the cone, outside it, with the exponent and with the smooth cone.
// Pixels within 0.5 degrees of the cutoff are skipped: there the float and double sides of the
// comparison cos_phi >= cos(cutoff) may legitimately disagree.
void expectSpot(bool smooth) {
    const glm::dvec3 color(0.6, 0.6, 0.9);
    Scene s = floorScene(matte(color));
    Light light;
    light.type = LightType::Spot;
    light.position = glm::dvec3(0.0, 2.0, 0.0);
    light.direction = glm::dvec3(0.0, -1.0, 0.0);
    light.intensity = glm::dvec3(3.0);
    light.attenuation = glm::dvec3(1.0, 0.0, 0.0);
    light.cutoff_deg = 30.0;
    light.exponent = 8.0;
    if (smooth) light.inner_deg = 20.0;
    s.lights.push_back(light);
    const FrameResult frame = renderOrFail(s, {.cutoff = 0.0});
    int inside = 0, outside = 0;
    for (int j = 0; j < kHeight; ++j)
        for (int i = 0; i < kWidth; ++i) {
            const Ray ray = pixelRay(s, i, j);
            if (ray.direction.y >= -1e-3) continue;
            const glm::dvec3 p = hitPlaneY(ray, 0.0);
            const glm::dvec3 to_p = p - light.position;
            const double d = glm::length(to_p);
            const double cos_phi = glm::dot(to_p / d, light.direction);
            const double phi = glm::degrees(std::acos(std::clamp(cos_phi, -1.0, 1.0)));
            if (std::abs(phi - 30.0) < 0.5 || std::abs(p.x) > 40 || std::abs(p.z) > 40) continue;
            double cone = 0.0;
            if (phi < 30.0) {
                if (smooth) {
                    const double c_out = std::cos(glm::radians(30.0)), c_in = std::cos(glm::radians(20.0));
                    const double t = std::clamp((cos_phi - c_out) / std::max(1e-3, c_in - c_out), 0.0, 1.0);
                    cone = t * t;
                } else {
                    cone = std::pow(cos_phi, 8.0);
                }
                ++inside;
            } else {
                ++outside;
            }
            const glm::dvec3 want = light.intensity * cone * 0.6 * color * cos_phi;
            // cos_phi^8 multiplies the relative error of cos_phi by 8. The smooth cone divides
            // (cos_phi - cos_cutoff) by cos(inner) - cos(cutoff) = 0.074 and squares it: an
            // error of 1e-6 in cos_phi (float positions) becomes 2 / 0.074 * 1e-6 = 2.7e-5 in
            // t^2, times the unconed value (<= 1.62 here).
            const double tolerance = smooth ? 1.62 * 2.7e-5 : 8.0 * kRelTol * want[0] + 1e-7;
            const glm::vec4 got = pixel(frame.radiance, i, j);
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(got[c], want[c], tolerance) << i << "," << j << " phi " << phi;
        }
    EXPECT_GT(inside, 20);
    EXPECT_GT(outside, 20);
}

TEST(AnalyticPixels, SpotLightWithExponentInsideAndOutsideTheCone) { expectSpot(false); }
TEST(AnalyticPixels, SpotLightWithSmoothConeInsideAndOutside) { expectSpot(true); }

TEST(AnalyticPixels, SpecularPeaksAtTheMirrorDirection) {
    Material m = matte({0.5, 0.5, 0.5});
    m.k_diffuse = 0.3;
    m.k_specular = 0.6;
    m.shininess = 32.0;
    m.specular_color = glm::dvec3(1.0, 0.9, 0.8);
    Scene s = floorScene(m);
    Light light;
    light.type = LightType::Directional;
    // Travelling down and towards +z, so its mirror direction (0, 1, 1) reaches the eye at
    // (0, 3, 3) from the floor point at the image centre.
    light.direction = glm::normalize(glm::dvec3(0.0, -1.0, 1.0));
    light.intensity = glm::dvec3(1.0);
    s.lights.push_back(light);
    double best_rv = 0.0;
    expectFloorPixels(s, [&](glm::dvec3 p, glm::dvec3 v) {
        const glm::dvec3 n(0.0, 1.0, 0.0);
        const glm::dvec3 l = light.direction;
        const glm::dvec3 r = l - 2.0 * glm::dot(n, l) * n;
        const double rv = std::max(glm::dot(r, v), 0.0);
        best_rv = std::max(best_rv, rv);
        (void)p;
        return 0.3 * m.color * glm::dot(-l, n) + 0.6 * m.specular_color * std::pow(rv, 32.0);
    }, 32.0 * kRelTol);
    EXPECT_GT(best_rv, 0.999) << "the view must contain the mirror direction";
}

TEST(AnalyticPixels, AmbientAloneIsAmbientTimesKaTimesColour) {
    const glm::dvec3 color(0.9, 0.5, 0.1);
    Scene s = floorScene(matte(color));
    s.ambient = glm::dvec3(0.3, 0.2, 1.0);
    expectFloorPixels(s, [&](glm::dvec3, glm::dvec3) { return s.ambient * 0.1 * color; }, kRelTol);
}

TEST(AnalyticPixels, EmissionIsAddedUnlit) {
    Material m = matte({0.5, 0.5, 0.5});
    m.emission = glm::dvec3(0.25, 0.5, 4.0);
    Scene s = floorScene(m);
    expectFloorPixels(s, [&](glm::dvec3, glm::dvec3) { return m.emission; }, kRelTol);
}

TEST(AnalyticPixels, BackgroundPixelsAreNeverLit) {
    Scene s = floorScene(matte({1, 1, 1}));
    s.image.background = glm::dvec3(0.1, 0.2, 0.3);
    s.ambient = glm::dvec3(5.0);
    lookAt(s, {0.0, 1.0, 3.0}, {0.0, 1.0, 0.0});  // level view: the top half is sky
    const FrameResult frame = renderOrFail(s);
    const glm::vec4 top = pixel(frame.radiance, kWidth / 2, 0);  // above the horizon
    EXPECT_EQ(top, glm::vec4(0.1f, 0.2f, 0.3f, 0.0f));
}

}  // namespace
}  // namespace gbr::test
