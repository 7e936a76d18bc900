// The built-in primitives of SPEC 2: unit-sized, centred, outward unit normals, windings
// that agree with them, UVs in [0,1], no degenerate triangles.
#include "scene/primitives.h"

#include <gtest/gtest.h>
#include <glm/gtx/norm.hpp>

#include <cmath>
#include <functional>
#include <ostream>
#include <string>

namespace gbr {
namespace {

// Float vertex data: positions and normals of unit-sized meshes carry ~1e-7 rounding.
constexpr float kTolerance = 1e-5f;

struct Case {
    PrimitiveKind kind;
    int segments;
    glm::vec3 box_min, box_max;
    // The point on the surface's "core" (centre, axis, or tube circle) nearest to p:
    // the outward normal at p points away from it.
    std::function<glm::vec3(glm::vec3 position, glm::vec3 normal)> core;
};

void PrintTo(const Case& c, std::ostream* out) { *out << int(c.kind) << "/" << c.segments; }

std::string caseName(const testing::TestParamInfo<Case>& info) {
    const char* names[] = {"plane", "cube", "sphere", "cylinder", "torus"};
    return std::string(names[int(info.param.kind)]) + "_" + std::to_string(info.param.segments);
}

glm::vec3 towardsCentre(glm::vec3, glm::vec3) { return glm::vec3(0.0f); }

// For the cylinder: side points face away from the axis, cap points away from the middle
// plane. Rim points belong to both, so the core depends on which surface the vertex is on.
glm::vec3 cylinderCore(glm::vec3 p, glm::vec3 n) {
    if (std::abs(n.y) > 0.5f) return glm::vec3(p.x, 0.0f, p.z);
    return glm::vec3(0.0f, p.y, 0.0f);
}

glm::vec3 torusCore(glm::vec3 p, glm::vec3 = {}) {
    const glm::vec2 radial = glm::normalize(glm::vec2(p.x, p.z)) * 0.35f;
    return glm::vec3(radial.x, 0.0f, radial.y);
}

glm::vec3 planeCore(glm::vec3 p, glm::vec3) { return p - glm::vec3(0.0f, 1.0f, 0.0f); }

class PrimitiveTest : public testing::TestWithParam<Case> {};

TEST_P(PrimitiveTest, BoundingBoxIsAsSpecified) {
    const Case& c = GetParam();
    const Mesh mesh = makePrimitive(c.kind, c.segments);
    ASSERT_FALSE(mesh.vertices.empty());
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const Vertex& v : mesh.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(lo[i], c.box_min[i], kTolerance) << "axis " << i;
        EXPECT_NEAR(hi[i], c.box_max[i], kTolerance) << "axis " << i;
    }
}

TEST_P(PrimitiveTest, NormalsAreUnitAndOutward) {
    const Case& c = GetParam();
    const Mesh mesh = makePrimitive(c.kind, c.segments);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, kTolerance);
        const glm::vec3 outward = v.position - c.core(v.position, v.normal);
        EXPECT_GT(glm::dot(v.normal, outward), 0.0f)
            << "normal (" << v.normal.x << ", " << v.normal.y << ", " << v.normal.z << ") at ("
            << v.position.x << ", " << v.position.y << ", " << v.position.z << ")";
    }
}

TEST_P(PrimitiveTest, WindingAgreesWithNormalsAndNoTriangleIsDegenerate) {
    const Case& c = GetParam();
    const Mesh mesh = makePrimitive(c.kind, c.segments);
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    ASSERT_GT(mesh.triangle_count(), 0u);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t* idx = &mesh.indices[t * 3];
        for (int k = 0; k < 3; ++k) ASSERT_LT(idx[k], mesh.vertices.size());
        const Vertex &a = mesh.vertices[idx[0]], &b = mesh.vertices[idx[1]], &d = mesh.vertices[idx[2]];
        const glm::vec3 face = glm::cross(b.position - a.position, d.position - a.position);
        EXPECT_GT(glm::length(face), 1e-7f) << "triangle " << t << " is degenerate";
        for (const Vertex* v : {&a, &b, &d})
            EXPECT_GT(glm::dot(face, v->normal), 0.0f) << "triangle " << t << " winds against its normals";
    }
}

TEST_P(PrimitiveTest, UvsLieInUnitSquare) {
    const Mesh mesh = makePrimitive(GetParam().kind, GetParam().segments);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_GE(v.uv0.x, 0.0f);
        EXPECT_LE(v.uv0.x, 1.0f);
        EXPECT_GE(v.uv0.y, 0.0f);
        EXPECT_LE(v.uv0.y, 1.0f);
    }
}

// Bounds of the unit primitives. Segment counts are multiples of 4 (the torus tube gets
// segments / 2, so 8 at least), so that vertices land exactly on the extremes.
INSTANTIATE_TEST_SUITE_P(
    Primitives, PrimitiveTest,
    testing::Values(
        Case{PrimitiveKind::Plane, 1, {-0.5f, 0, -0.5f}, {0.5f, 0, 0.5f}, planeCore},
        Case{PrimitiveKind::Plane, 7, {-0.5f, 0, -0.5f}, {0.5f, 0, 0.5f}, planeCore},
        Case{PrimitiveKind::Cube, 1, glm::vec3(-0.5f), glm::vec3(0.5f), towardsCentre},
        Case{PrimitiveKind::Sphere, 4, glm::vec3(-0.5f), glm::vec3(0.5f), towardsCentre},
        Case{PrimitiveKind::Sphere, 32, glm::vec3(-0.5f), glm::vec3(0.5f), towardsCentre},
        Case{PrimitiveKind::Cylinder, 4, glm::vec3(-0.5f), glm::vec3(0.5f), cylinderCore},
        Case{PrimitiveKind::Cylinder, 32, glm::vec3(-0.5f), glm::vec3(0.5f), cylinderCore},
        Case{PrimitiveKind::Torus, 8, {-0.5f, -0.15f, -0.5f}, {0.5f, 0.15f, 0.5f}, torusCore},
        Case{PrimitiveKind::Torus, 48, {-0.5f, -0.15f, -0.5f}, {0.5f, 0.15f, 0.5f}, torusCore}),
    caseName);

TEST(Primitives, CubeHas24VerticesAndFlatFaces) {
    const Mesh cube = makePrimitive(PrimitiveKind::Cube, 1);
    EXPECT_EQ(cube.vertices.size(), 24u);
    EXPECT_EQ(cube.triangle_count(), 12u);
    for (const Vertex& v : cube.vertices) {
        // A flat face's normal is an axis, and the vertex lies on that face's plane.
        EXPECT_NEAR(glm::dot(v.position, v.normal), 0.5f, kTolerance);
        EXPECT_NEAR(std::abs(v.normal.x) + std::abs(v.normal.y) + std::abs(v.normal.z), 1.0f, kTolerance);
    }
}

TEST(Primitives, SphereAndTorusPointsLieOnTheSurface) {
    for (const Vertex& v : makePrimitive(PrimitiveKind::Sphere, 24).vertices)
        EXPECT_NEAR(glm::length(v.position), 0.5f, kTolerance);
    for (const Vertex& v : makePrimitive(PrimitiveKind::Torus, 24).vertices)
        EXPECT_NEAR(glm::length(v.position - torusCore(v.position)), 0.15f, kTolerance);
}

TEST(Primitives, PlaneSubdivisionCounts) {
    const Mesh plane = makePrimitive(PrimitiveKind::Plane, 4);
    EXPECT_EQ(plane.vertices.size(), 25u);
    EXPECT_EQ(plane.triangle_count(), 32u);
    for (const Vertex& v : plane.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
}

TEST(Primitives, NamesMapToKinds) {
    EXPECT_EQ(primitiveFromName("plane"), PrimitiveKind::Plane);
    EXPECT_EQ(primitiveFromName("cube"), PrimitiveKind::Cube);
    EXPECT_EQ(primitiveFromName("sphere"), PrimitiveKind::Sphere);
    EXPECT_EQ(primitiveFromName("cylinder"), PrimitiveKind::Cylinder);
    EXPECT_EQ(primitiveFromName("torus"), PrimitiveKind::Torus);
    EXPECT_EQ(primitiveFromName("Sphere"), std::nullopt);
    EXPECT_EQ(primitiveFromName("sphre"), std::nullopt);
}

}  // namespace
}  // namespace gbr
