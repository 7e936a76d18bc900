// SPEC 4.3: no output pixel is ever NaN or Inf, whatever the scene does numerically.
#include "support/gl_test_support.h"

#include <glm/gtc/matrix_transform.hpp>

namespace gbr::test {
namespace {

int nonFinitePixels(const ImageRGBA& image) {
    int bad = 0;
    for (float v : image.pixels) bad += std::isfinite(v) ? 0 : 1;
    return bad;
}

Scene hostileScene() {
    Scene s = emptyScene(80, 60);
    Material zero_shininess;
    zero_shininess.name = "shininess0";
    zero_shininess.shininess = 0.0;  // x^0 = 1, including for x = 0
    zero_shininess.double_sided = true;
    const int m = addMaterial(s, zero_shininess);
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(6, 1, 6)), m);
    // A sphere whose normals are all zero: shading must fall back to the geometric normal.
    Mesh broken = makePrimitive(PrimitiveKind::Sphere, 24);
    for (Vertex& v : broken.vertices) v.normal = glm::vec3(0.0f);
    s.meshes.push_back(broken);
    addInstance(s, int(s.meshes.size()) - 1, glm::translate(glm::dmat4(1.0), glm::dvec3(0.8, 0.5, 0)), m);
    lookAt(s, {0, 2, 3}, {0, 0, 0});
    // A light exactly on the floor, in view.
    Light on_surface;
    on_surface.type = LightType::Point;
    on_surface.position = glm::dvec3(-0.5, 0.0, 0.5);
    on_surface.attenuation = glm::dvec3(0.0, 0.0, 1.0);  // D(0) = 0: floored at 1e-8
    s.lights.push_back(on_surface);
    Light wide_spot;
    wide_spot.type = LightType::Spot;
    wide_spot.position = glm::dvec3(0, 1.5, 0);
    wide_spot.cutoff_deg = 90.0;
    wide_spot.exponent = 0.0;
    s.lights.push_back(wide_spot);
    Light huge;
    huge.type = LightType::Directional;
    huge.direction = glm::dvec3(0, -1, 0);
    huge.intensity = glm::dvec3(1e38);  // overflows float when summed: must saturate
    s.lights.push_back(huge);
    return s;
}

TEST(Numerics, HostileSceneHasNoNanOrInfWithEitherStrategy) {
    const Scene s = hostileScene();
    for (LightingStrategy strategy : {LightingStrategy::Forward, LightingStrategy::DeferredNaive}) {
        const FrameResult frame = renderOrFail(s, {.strategy = strategy, .cutoff = 0.0});
        EXPECT_GT(frame.covered_pixels, 100u);
        EXPECT_EQ(nonFinitePixels(frame.radiance), 0) << strategyName(strategy);
    }
}

TEST(Numerics, ZeroNormalsFallBackToTheGeometricNormal) {
    // A floor whose vertex normals are zero must shade like one with +y normals.
    Scene good = emptyScene(48, 32);
    const int m = addMaterial(good, Material{.name = "m", .k_specular = 0.0});
    Mesh plane = makePrimitive(PrimitiveKind::Plane, 1);
    good.meshes.push_back(plane);
    addInstance(good, 0, glm::scale(glm::dmat4(1.0), glm::dvec3(20, 1, 20)), m);
    lookAt(good, {0, 2, 2}, {0, 0, 0});
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(0.3, -1, 0.2));
    good.lights.push_back(sun);
    Scene broken = good;
    for (Vertex& v : broken.meshes[0].vertices) v.normal = glm::vec3(0.0f);
    const FrameResult a = renderOrFail(good, {.cutoff = 0.0});
    const FrameResult b = renderOrFail(broken, {.cutoff = 0.0});
    // The geometric normal comes from screen-space derivatives of the position: float
    // rounding of those differences allows ~1e-4 relative error in the normal.
    for (std::size_t i = 0; i < a.radiance.pixels.size(); ++i)
        ASSERT_NEAR(a.radiance.pixels[i], b.radiance.pixels[i], 1e-3) << "component " << i;
}

// A point light lying in the floor's plane: dot(-l, n) = 0 exactly, so SPEC 4.2 gives no
// diffuse and no highlight; float rounding of view-space positions must not open the gate
// (shininess 0 would otherwise light one side with the full k_s I).
TEST(Numerics, LightInTheSurfacePlaneLightsNothing) {
    Scene s = emptyScene(60, 40);
    Material m;
    m.name = "m";
    m.shininess = 0.0;
    m.double_sided = true;
    const int mat = addMaterial(s, m);
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(4, 1, 4)), mat);
    lookAt(s, {0, 2, 6}, {0, 0, 0});
    Light in_plane;
    in_plane.type = LightType::Point;
    in_plane.position = glm::dvec3(0.0);
    s.lights.push_back(in_plane);
    for (LightingStrategy strategy : {LightingStrategy::Forward, LightingStrategy::DeferredNaive}) {
        const FrameResult frame = renderOrFail(s, {.strategy = strategy, .cutoff = 0.0});
        EXPECT_GT(frame.covered_pixels, 100u);
        float brightest = 0.0f;
        for (std::size_t i = 0; i < frame.radiance.pixels.size(); i += 4)
            for (int c = 0; c < 3; ++c) brightest = std::max(brightest, frame.radiance.pixels[i + c]);
        EXPECT_EQ(brightest, 0.0f) << strategyName(strategy);
    }
}

}  // namespace
}  // namespace gbr::test
