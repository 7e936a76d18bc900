// Unit primitives of SPEC 2. Every surface is built from vertices that already carry their
// outward normal; triangles are emitted through one helper that orients them to agree with
// those normals and drops the zero-area ones (the collapsed rows at sphere poles), so the
// winding rule cannot be broken by a sign slip in any single generator.
#include "scene/primitives.h"

#include "util/pi.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace gbr {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

Vertex makeVertex(glm::dvec3 position, glm::dvec3 normal, glm::dvec2 uv) {
    Vertex v;
    v.position = glm::vec3(position);
    v.normal = glm::vec3(glm::normalize(normal));
    v.uv0 = glm::vec2(uv);
    return v;
}

std::uint32_t addVertex(Mesh& mesh, const Vertex& v) {
    mesh.vertices.push_back(v);
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

// Appends triangle (a, b, c), flipped if needed so that it is counter-clockwise seen from
// the side its vertex normals point to. Zero-area triangles are skipped.
void addTriangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::vec3 pa = mesh.vertices[a].position;
    const glm::vec3 face = glm::cross(mesh.vertices[b].position - pa, mesh.vertices[c].position - pa);
    if (glm::dot(face, face) == 0.0f) return;
    const glm::vec3 n = mesh.vertices[a].normal + mesh.vertices[b].normal + mesh.vertices[c].normal;
    if (glm::dot(face, n) < 0.0f) std::swap(b, c);
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// A (columns+1) x (rows+1) vertex grid over (u, v) in [0,1]^2, with `surface(u, v)` giving
// position and normal; the seam column is duplicated so UVs stay continuous.
template <class Surface>
void addGrid(Mesh& mesh, int columns, int rows, Surface surface) {
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int r = 0; r <= rows; ++r) {
        for (int c = 0; c <= columns; ++c) {
            const glm::dvec2 uv{double(c) / columns, double(r) / rows};
            const auto [position, normal] = surface(uv.x, uv.y);
            addVertex(mesh, makeVertex(position, normal, uv));
        }
    }
    const auto at = [&](int c, int r) { return first + std::uint32_t(r * (columns + 1) + c); };
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < columns; ++c) {
            addTriangle(mesh, at(c, r), at(c + 1, r), at(c + 1, r + 1));
            addTriangle(mesh, at(c, r), at(c + 1, r + 1), at(c, r + 1));
        }
    }
}

struct SurfacePoint {
    glm::dvec3 position;
    glm::dvec3 normal;
};

// Unit direction around the y axis for u in [0,1]: u = 0 at -z (the seam faces away from
// a default camera), growing to the right as seen from +z, like the glTF sample spheres.
glm::dvec3 aroundY(double u) {
    const double phi = kTwoPi * u;
    return {-std::sin(phi), 0.0, -std::cos(phi)};
}

Mesh makePlane(int subdivisions) {
    Mesh mesh;
    mesh.name = "plane";
    // v grows towards +z, so the top row of a texture lies at the far edge (z = -0.5).
    addGrid(mesh, subdivisions, subdivisions, [](double u, double v) {
        return SurfacePoint{{u - 0.5, 0.0, v - 0.5}, {0.0, 1.0, 0.0}};
    });
    return mesh;
}

Mesh makeCube() {
    Mesh mesh;
    mesh.name = "cube";
    struct Face {
        glm::dvec3 normal, right, up;  // right x up = normal: the face seen from outside
    };
    constexpr Face kFaces[] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    };
    for (const Face& face : kFaces) {
        std::uint32_t corner[2][2];
        for (int s = 0; s < 2; ++s) {
            for (int t = 0; t < 2; ++t) {
                const double x = s * 2.0 - 1.0, y = t * 2.0 - 1.0;
                const glm::dvec3 p = 0.5 * (face.normal + x * face.right + y * face.up);
                corner[s][t] = addVertex(mesh, makeVertex(p, face.normal, {s, 1 - t}));
            }
        }
        addTriangle(mesh, corner[0][0], corner[1][0], corner[1][1]);
        addTriangle(mesh, corner[0][0], corner[1][1], corner[0][1]);
    }
    return mesh;
}

Mesh makeSphere(int segments) {
    Mesh mesh;
    mesh.name = "sphere";
    const int rings = std::max(2, segments / 2);
    addGrid(mesh, segments, rings, [](double u, double v) {
        const double theta = kPi * v;  // 0 at the north pole (+y)
        // Exact poles, so the collapsed first and last rows are dropped as zero-area.
        const double sin_theta = (v == 0.0 || v == 1.0) ? 0.0 : std::sin(theta);
        const glm::dvec3 n = sin_theta * aroundY(u) + glm::dvec3(0.0, std::cos(theta), 0.0);
        return SurfacePoint{0.5 * n, n};
    });
    return mesh;
}

// A flat disc of radius 0.5 at height y, facing +y or -y; UVs are the XZ projection.
void addDisc(Mesh& mesh, int segments, double y) {
    const glm::dvec3 normal{0.0, y > 0.0 ? 1.0 : -1.0, 0.0};
    const auto uvOf = [](glm::dvec3 p) { return glm::dvec2(p.x + 0.5, p.z + 0.5); };
    const glm::dvec3 centre{0.0, y, 0.0};
    const std::uint32_t mid = addVertex(mesh, makeVertex(centre, normal, uvOf(centre)));
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int i = 0; i < segments; ++i) {
        const glm::dvec3 p = 0.5 * aroundY(double(i) / segments) + glm::dvec3(0.0, y, 0.0);
        addVertex(mesh, makeVertex(p, normal, uvOf(p)));
    }
    for (int i = 0; i < segments; ++i)
        addTriangle(mesh, mid, first + std::uint32_t(i), first + std::uint32_t((i + 1) % segments));
}

Mesh makeCylinder(int segments) {
    Mesh mesh;
    mesh.name = "cylinder";
    addGrid(mesh, segments, 1, [](double u, double v) {
        const glm::dvec3 radial = aroundY(u);
        return SurfacePoint{0.5 * radial + glm::dvec3(0.0, 0.5 - v, 0.0), radial};
    });
    addDisc(mesh, segments, 0.5);
    addDisc(mesh, segments, -0.5);
    return mesh;
}

Mesh makeTorus(int segments) {
    constexpr double kMajor = 0.35, kMinor = 0.15;
    Mesh mesh;
    mesh.name = "torus";
    const int tube_segments = std::max(3, segments / 2);
    addGrid(mesh, segments, tube_segments, [](double u, double v) {
        const glm::dvec3 radial = aroundY(u);
        const double psi = kTwoPi * v;  // 0 on the top of the tube
        const glm::dvec3 n = std::sin(psi) * radial + glm::dvec3(0.0, std::cos(psi), 0.0);
        return SurfacePoint{kMajor * radial + kMinor * n, n};
    });
    return mesh;
}

}  // namespace

std::optional<PrimitiveKind> primitiveFromName(std::string_view name) {
    if (name == "plane") return PrimitiveKind::Plane;
    if (name == "cube") return PrimitiveKind::Cube;
    if (name == "sphere") return PrimitiveKind::Sphere;
    if (name == "cylinder") return PrimitiveKind::Cylinder;
    if (name == "torus") return PrimitiveKind::Torus;
    return std::nullopt;
}

int defaultSegments(PrimitiveKind kind) {
    switch (kind) {
    case PrimitiveKind::Plane: return 1;
    case PrimitiveKind::Cube: return 1;
    case PrimitiveKind::Sphere: return 32;
    case PrimitiveKind::Cylinder: return 32;
    case PrimitiveKind::Torus: return 48;
    }
    return 1;
}

Mesh makePrimitive(PrimitiveKind kind, int segments) {
    switch (kind) {
    case PrimitiveKind::Plane: return makePlane(std::max(1, segments));
    case PrimitiveKind::Cube: return makeCube();
    case PrimitiveKind::Sphere: return makeSphere(std::max(3, segments));
    case PrimitiveKind::Cylinder: return makeCylinder(std::max(3, segments));
    case PrimitiveKind::Torus: return makeTorus(std::max(3, segments));
    }
    return makeCube();
}

}  // namespace gbr
