#include "passes/transparency_pass.h"

#include "passes/draw_surfaces.h"
#include "passes/geometry_pass.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <span>

namespace gbr {

double viewDepth(const glm::dmat4& model_view, const glm::dvec3& local) {
    return -(model_view * glm::dvec4(local, 1.0)).z;
}

std::vector<std::size_t> transparentDrawOrder(const Scene& scene, const std::vector<SurfaceDraw>& draws,
                                              const glm::dmat4& view) {
    std::vector<std::size_t> order;
    std::vector<double> depth(draws.size(), 0.0);
    for (std::size_t i = 0; i < draws.size(); ++i) {
        if (!draws[i].transparent) continue;
        const Mesh& mesh = scene.meshes[std::size_t(draws[i].mesh)];
        glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
        for (const Vertex& v : mesh.vertices) {
            lo = glm::min(lo, glm::dvec3(v.position));
            hi = glm::max(hi, glm::dvec3(v.position));
        }
        depth[i] = viewDepth(view * draws[i].transform, 0.5 * (lo + hi));
        order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return depth[a] != depth[b] ? depth[a] > depth[b] : a < b;
    });
    return order;
}

bool meshIsPlanar(const Mesh& mesh) {
    // The plane of the first triangle with a usable normal; every vertex within a millionth
    // of the mesh's extent of it (float vertex data is good to ~1e-7 of the extent).
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const Vertex& v : mesh.vertices) {
        lo = glm::min(lo, glm::dvec3(v.position));
        hi = glm::max(hi, glm::dvec3(v.position));
    }
    const double extent = glm::length(hi - lo);
    if (!(extent > 0.0)) return true;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::dvec3 a(mesh.vertices[mesh.indices[t]].position);
        const glm::dvec3 n = glm::cross(glm::dvec3(mesh.vertices[mesh.indices[t + 1]].position) - a,
                                        glm::dvec3(mesh.vertices[mesh.indices[t + 2]].position) - a);
        const double length = glm::length(n);
        if (!(length > 1e-12 * extent * extent)) continue;
        const glm::dvec3 unit = n / length;
        for (const Vertex& v : mesh.vertices)
            if (std::abs(glm::dot(glm::dvec3(v.position) - a, unit)) > 1e-6 * extent) return false;
        return true;
    }
    return true;  // every triangle degenerate: nothing to sort
}

std::vector<std::uint32_t> trianglesBackToFront(const Mesh& mesh, const glm::dmat4& model_view) {
    // The centroid's depth is the mean of its corners' depths (depth is affine), so each
    // vertex is transformed once.
    std::vector<double> vertex_depth(mesh.vertices.size());
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        vertex_depth[v] = viewDepth(model_view, glm::dvec3(mesh.vertices[v].position));
    const std::size_t count = mesh.indices.size() / 3;
    std::vector<double> depth(count);
    for (std::size_t t = 0; t < count; ++t)
        depth[t] = vertex_depth[mesh.indices[3 * t]] + vertex_depth[mesh.indices[3 * t + 1]] +
                   vertex_depth[mesh.indices[3 * t + 2]];
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return depth[a] != depth[b] ? depth[a] > depth[b] : a < b;
    });
    std::vector<std::uint32_t> indices;
    indices.reserve(count * 3);
    for (std::uint32_t t : order)
        indices.insert(indices.end(), mesh.indices.begin() + 3 * t, mesh.indices.begin() + 3 * t + 3);
    return indices;
}

Result<TransparencyPassOutput> runTransparencyPass(const TransparencyPassInput& in, HdrTarget& target,
                                                   ProgramCache& programs) {
    ShaderFeatures features = in.features;
    features.write_ids = false;    // transparent surfaces have no G-buffer entry
    features.write_terms = false;  // the dump's terms are those of the opaque surface (SPEC 7)
    auto program = programs.get("geometry.vert", "transparent.frag", features);
    if (!program) return std::unexpected(program.error());

    TransparencyPassOutput out;
    const std::vector<std::size_t> order = transparentDrawOrder(in.scene, in.resources.draws, in.view.view);
    // Sorted index lists live until the frame's draws are submitted.
    std::vector<gl::Buffer> sorted(order.size());
    std::vector<bool> planar(in.scene.meshes.size(), false), planar_known(in.scene.meshes.size(), false);
    for (std::size_t k = 0; k < order.size(); ++k) {
        const SurfaceDraw& d = in.resources.draws[order[k]];
        const Mesh& mesh = in.scene.meshes[std::size_t(d.mesh)];
        if (!planar_known[std::size_t(d.mesh)]) {
            planar[std::size_t(d.mesh)] = meshIsPlanar(mesh);
            planar_known[std::size_t(d.mesh)] = true;
        }
        if (planar[std::size_t(d.mesh)]) continue;
        const auto indices = trianglesBackToFront(mesh, in.view.view * d.transform);
        sorted[k] = gl::Buffer::fromSpan(mesh.name + " back-to-front indices",
                                         std::span<const std::uint32_t>(indices));
        ++out.triangle_sorted_draws;
    }

    target.framebuffer.bind();
    // Only the radiance blends; dump terms stay those of the opaque surface.
    target.framebuffer.setDrawBuffers(1);
    glViewport(0, 0, in.view.width, in.view.height);
    setReversedZDepth(false);  // tested against the opaque depth, never written
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    // rgb: C = a C_t + (1 - a) C_behind; alpha: A = a + (1 - a) A_behind, which is
    // 1 - prod(1 - a_i) over background and 1 over opaque, as the reference composites.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    (*program)->use();
    for (std::size_t k = 0; k < order.size(); ++k) {
        out.triangles += drawSurface(in.resources, in.view, **program, in.resources.draws[order[k]],
                                     sorted[k] ? &sorted[k] : nullptr);
        ++out.draws;
    }
    resetSurfaceState();
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    target.framebuffer.setDrawBuffers(1 + int(target.terms.size()));
    return out;
}

}  // namespace gbr
