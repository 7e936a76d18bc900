#include "scene/gltf_tangents.h"

#include <cmath>

namespace gbr::gltf {
namespace {

glm::vec3 anyPerpendicular(const glm::vec3& n) {
    // Cross with the axis least aligned with n, so the result is never near zero.
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(n, axis));
}

}  // namespace

void computeTangents(Mesh& mesh, int texcoord) {
    const std::size_t n = mesh.vertices.size();
    std::vector<glm::dvec3> tan(n, glm::dvec3(0.0)), bitan(n, glm::dvec3(0.0));
    const auto uv = [&](std::uint32_t i) {
        return glm::dvec2(texcoord == 1 ? mesh.vertices[i].uv1 : mesh.vertices[i].uv0);
    };
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1],
                            i2 = mesh.indices[t + 2];
        const glm::dvec3 p0 = mesh.vertices[i0].position;
        const glm::dvec3 e1 = glm::dvec3(mesh.vertices[i1].position) - p0;
        const glm::dvec3 e2 = glm::dvec3(mesh.vertices[i2].position) - p0;
        const glm::dvec2 d1 = uv(i1) - uv(i0), d2 = uv(i2) - uv(i0);
        const double det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20) continue;  // no UV parametrisation on this triangle
        // Multiplying by sign(det) instead of dividing by det weights each triangle's tangent
        // by its UV-space area, so slivers with tiny UV areas do not dominate a vertex.
        const double s = det > 0.0 ? 1.0 : -1.0;
        const glm::dvec3 t_dir = (e1 * d2.y - e2 * d1.y) * s;
        // glTF's v runs down the image while the normal map's green axis points up it, so the
        // bitangent that decides the handedness is -dp/dv (as MikkTSpace on v-up UVs gives).
        const glm::dvec3 b_dir = -(e2 * d1.x - e1 * d2.x) * s;
        for (const std::uint32_t i : {i0, i1, i2}) {
            tan[i] += t_dir;
            bitan[i] += b_dir;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        Vertex& v = mesh.vertices[i];
        const glm::dvec3 nrm = v.normal;
        glm::dvec3 t = tan[i] - nrm * glm::dot(nrm, tan[i]);
        const double len = glm::length(t);
        if (!(len > 1e-12)) {
            v.tangent = glm::vec4(anyPerpendicular(v.normal), 1.0f);
            continue;
        }
        t /= len;
        const double w = glm::dot(glm::cross(nrm, t), bitan[i]) < 0.0 ? -1.0 : 1.0;
        v.tangent = glm::vec4(glm::vec3(t), static_cast<float>(w));
    }
    mesh.has_tangents = true;
}

}  // namespace gbr::gltf
