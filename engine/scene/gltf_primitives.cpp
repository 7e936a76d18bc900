#include "scene/gltf_primitives.h"

#include "scene/gltf_accessors.h"
#include "scene/gltf_tangents.h"

#include <cmath>
#include <limits>

namespace gbr::gltf {
namespace {

// glTF 2.0 "Meshes": the vertex order of each triangle of a strip or fan.
std::vector<std::uint32_t> toTriangleList(const std::vector<std::uint32_t>& in, int mode) {
    std::vector<std::uint32_t> out;
    if (in.size() < 3) return out;
    const std::size_t tris = in.size() - 2;
    out.reserve(tris * 3);
    for (std::size_t i = 0; i < tris; ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            out.insert(out.end(), {in[i], in[i + 1 + i % 2], in[i + 2 - i % 2]});
        } else {  // fan
            out.insert(out.end(), {in[i + 1], in[i + 2], in[0]});
        }
    }
    return out;
}

glm::vec3 faceNormal(const Mesh& m, std::size_t t) {
    const glm::dvec3 p0 = m.vertices[m.indices[t]].position;
    const glm::dvec3 p1 = m.vertices[m.indices[t + 1]].position;
    const glm::dvec3 p2 = m.vertices[m.indices[t + 2]].position;
    const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
    const double len = glm::length(c);
    // A zero-area triangle covers no pixel; any unit normal keeps the data valid.
    return len > 0.0 ? glm::vec3(c / len) : glm::vec3(0.0f, 0.0f, 1.0f);
}

// No NORMAL: every triangle gets its own three vertices carrying the face normal.
void flatNormals(Mesh& m) {
    std::vector<Vertex> out;
    out.reserve(m.indices.size());
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::vec3 n = faceNormal(m, t);
        for (int k = 0; k < 3; ++k) {
            Vertex v = m.vertices[m.indices[t + static_cast<std::size_t>(k)]];
            v.normal = n;
            out.push_back(v);
        }
    }
    m.vertices = std::move(out);
    for (std::size_t i = 0; i < m.indices.size(); ++i) m.indices[i] = static_cast<std::uint32_t>(i);
}

// Given normals are normalised; zero ones (legal bytes, useless data) take the area-weighted
// normal of their faces, so that every normal the renderer sees has unit length.
void repairNormals(Mesh& m) {
    std::vector<char> zero(m.vertices.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        const float len = glm::length(m.vertices[i].normal);
        if (len > 1e-20f) {
            m.vertices[i].normal /= len;
        } else {
            zero[i] = 1;
            any = true;
        }
    }
    if (!any) return;
    std::vector<glm::dvec3> sum(m.vertices.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::dvec3 p0 = m.vertices[m.indices[t]].position;
        const glm::dvec3 c = glm::cross(glm::dvec3(m.vertices[m.indices[t + 1]].position) - p0,
                                        glm::dvec3(m.vertices[m.indices[t + 2]].position) - p0);
        for (int k = 0; k < 3; ++k) sum[m.indices[t + static_cast<std::size_t>(k)]] += c;
    }
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        if (!zero[i]) continue;
        const double len = glm::length(sum[i]);
        m.vertices[i].normal = len > 0.0 ? glm::vec3(sum[i] / len) : glm::vec3(0, 0, 1);
    }
}

}  // namespace

Result<std::optional<Mesh>> buildPrimitive(const Context& ctx, int mesh_index, int prim_index,
                                           int material, std::optional<int> normal_map_uv) {
    const auto& prim = ctx.model.meshes[static_cast<std::size_t>(mesh_index)]
                           .primitives[static_cast<std::size_t>(prim_index)];
    const std::string where = primitiveElement(mesh_index, prim_index);
    const int mode = prim.mode;
    if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE ||
        mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP)
        return std::optional<Mesh>();
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
        return std::unexpected(ctx.error(where + ".mode", "invalid value " + std::to_string(mode)));

    const auto attr = [&](const char* name) {
        const auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    const int a_pos = attr("POSITION");
    if (a_pos < 0) return std::unexpected(ctx.error(where, "has no POSITION attribute"));
    auto pos = readFloats(ctx, a_pos, where, "POSITION", {TINYGLTF_TYPE_VEC3});
    if (!pos) return std::unexpected(pos.error());
    const std::size_t count = pos->count;
    if (count >= std::numeric_limits<std::uint32_t>::max())
        return std::unexpected(ctx.error(where, "more than 2^32 - 1 vertices"));

    Mesh m;
    m.name = ctx.name + ": " + where;
    m.material = material;
    m.vertices.resize(count);
    for (std::size_t i = 0; i < count; ++i) m.vertices[i].position = glm::vec3(pos->get(i));

    // Optional attributes: same count as POSITION, types as glTF 2.0 allows.
    const auto optional =
        [&](const char* name,
            std::initializer_list<int> types) -> Result<std::optional<FloatArray>> {
        const int a = attr(name);
        if (a < 0) return std::optional<FloatArray>();
        auto data = readFloats(ctx, a, where, name, types);
        if (!data) return std::unexpected(data.error());
        if (data->count != count)
            return std::unexpected(
                ctx.error(where, indexed("accessors", static_cast<std::size_t>(a)) + " (" + name +
                                     "): count " + std::to_string(data->count) +
                                     " differs from POSITION's " + std::to_string(count)));
        return std::optional<FloatArray>(std::move(*data));
    };
    auto normal = optional("NORMAL", {TINYGLTF_TYPE_VEC3});
    if (!normal) return std::unexpected(normal.error());
    auto tangent = optional("TANGENT", {TINYGLTF_TYPE_VEC4});
    if (!tangent) return std::unexpected(tangent.error());
    auto uv0 = optional("TEXCOORD_0", {TINYGLTF_TYPE_VEC2});
    if (!uv0) return std::unexpected(uv0.error());
    auto uv1 = optional("TEXCOORD_1", {TINYGLTF_TYPE_VEC2});
    if (!uv1) return std::unexpected(uv1.error());
    auto color = optional("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4});
    if (!color) return std::unexpected(color.error());
    for (std::size_t i = 0; i < count; ++i) {
        Vertex& v = m.vertices[i];
        if (*normal) v.normal = glm::vec3((*normal)->get(i));
        if (*uv0) v.uv0 = glm::vec2((*uv0)->get(i));
        if (*uv1) v.uv1 = glm::vec2((*uv1)->get(i));
        if (*color) v.color = (*color)->get(i, 1.0f);
        if (*tangent) {
            const glm::vec4 t = (*tangent)->get(i);
            const float len = glm::length(glm::vec3(t));
            v.tangent = glm::vec4(len > 1e-20f ? glm::vec3(t) / len : glm::vec3(1, 0, 0),
                                  t.w < 0.0f ? -1.0f : 1.0f);
        }
    }
    m.has_vertex_colors = color->has_value();
    m.has_tangents = tangent->has_value();

    std::vector<std::uint32_t> indices;
    if (prim.indices >= 0) {
        auto read = readIndices(ctx, prim.indices, where);
        if (!read) return std::unexpected(read.error());
        indices = std::move(*read);
        for (std::size_t k = 0; k < indices.size(); ++k)
            if (indices[k] >= count)
                return std::unexpected(ctx.error(
                    where, indexed("accessors", static_cast<std::size_t>(prim.indices)) +
                               " (indices): index " + std::to_string(indices[k]) + " at position " +
                               std::to_string(k) + " is not below the vertex count " +
                               std::to_string(count)));
    } else {
        indices.resize(count);
        for (std::size_t i = 0; i < count; ++i) indices[i] = static_cast<std::uint32_t>(i);
    }
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (indices.size() % 3 != 0) {
            ctx.warn(where, std::to_string(indices.size()) +
                                " indices are not a multiple of 3; the last " +
                                std::to_string(indices.size() % 3) + " are ignored");
            indices.resize(indices.size() - indices.size() % 3);
        }
        m.indices = std::move(indices);
    } else {
        m.indices = toTriangleList(indices, mode);
    }
    if (m.indices.empty()) return std::unexpected(ctx.error(where, "has no complete triangle"));

    if (*normal) {
        repairNormals(m);
    } else {
        flatNormals(m);
    }
    if (normal_map_uv && !m.has_tangents) {
        computeTangents(m, *normal_map_uv);
    } else if (m.has_tangents) {
        // Keep stored tangents perpendicular to the (possibly repaired) normal.
        for (Vertex& v : m.vertices) {
            glm::vec3 t =
                glm::vec3(v.tangent) - v.normal * glm::dot(v.normal, glm::vec3(v.tangent));
            const float len = glm::length(t);
            if (len > 1e-6f) v.tangent = glm::vec4(t / len, v.tangent.w);
        }
    }
    return std::optional<Mesh>(std::move(m));
}

}  // namespace gbr::gltf
