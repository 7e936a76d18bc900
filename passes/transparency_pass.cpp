#include "passes/transparency_pass.h"

#include "passes/draw_surfaces.h"
#include "passes/frame_context.h"
#include "passes/lighting_strategies.h"
#include "passes/pass_state.h"
#include "passes/shadow_pass.h"
#include "passes/target_pool.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <span>

namespace gbr {
namespace {
// In units of the depth buffer's resolution at the surface (2^(e - 23) for a 32-bit float
// depth of exponent e): 8 x 2^-23 = 9.5e-7 of the depth, SPEC 4.1's position precision
// (1e-6), which the reference applies to the same test (hiddenByOpaque); above the rounding of
// two planes' interpolated depths (docs/accuracy.md, "Coplanar hits").
constexpr float kCoplanarDepthOffsetUnits = 8.0f;
}  // namespace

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

void addTransparencyPass(PassGraph& graph, const FrameContext& frame) {
    const std::size_t draws = frame.plan.transparent_draws;
    PassDeclaration pass{
        .name = "transparency",
        .reads = {resource::kTransparentSurfaces, resource::kLights, resource::kLightReach, resource::kMaterials,
                  kDepthAttachment},
        .modifies = {{litRadiance(frame.plan.strategy), resource::kBlendedRadiance}},
        .enabled = true,
        .reason = draws > 0 ? std::to_string(draws) + " transparent draw" + (draws == 1 ? "" : "s") +
                                  ", sorted back to front, blended over"
                            : "forced on with nothing to draw (RenderOptions::disable_skips)",
    };
    addShadowReads(pass.reads, frame);
    pass.execute = [&frame](PassResources& res) -> Result<void> {
        ShaderFeatures features = frame.plan.features;
        features.write_ids = false;    // transparent surfaces have no G-buffer entry
        features.write_terms = false;  // the dump's terms are those of the opaque surface (SPEC 7)
        auto program = frame.programs->get("geometry.vert", "transparent.frag", features);
        if (!program) return std::unexpected(program.error());
        bindShadowMaps(res, frame);
        const Scene& scene = frame.scene;
        const SceneResources& resources = *frame.resources;
        const std::vector<std::size_t> order = transparentDrawOrder(scene, resources.draws, frame.view.view);
        // Sorted index lists live until the frame's draws are submitted.
        std::vector<gl::Buffer> sorted(order.size());
        std::vector<bool> planar(scene.meshes.size(), false), planar_known(scene.meshes.size(), false);
        for (std::size_t k = 0; k < order.size(); ++k) {
            const SurfaceDraw& d = resources.draws[order[k]];
            const Mesh& mesh = scene.meshes[std::size_t(d.mesh)];
            if (!planar_known[std::size_t(d.mesh)]) {
                planar[std::size_t(d.mesh)] = meshIsPlanar(mesh);
                planar_known[std::size_t(d.mesh)] = true;
            }
            if (planar[std::size_t(d.mesh)]) continue;
            const auto indices = trianglesBackToFront(mesh, frame.view.view * d.transform);
            sorted[k] = gl::Buffer::fromSpan(mesh.name + " back-to-front indices",
                                             std::span<const std::uint32_t>(indices));
        }
        // Only the radiance blends; dump terms stay those of the opaque surface.
        auto fb = res.framebuffer({resource::kBlendedRadiance}, kDepthAttachment);
        if (!fb) return std::unexpected(fb.error());
        (*fb)->bind();
        // Tested against the opaque depth, never written; pushed back (smaller depth, reversed-Z)
        // by kCoplanarDepthOffsetUnits so that a transparent face in an opaque one's plane fails
        // the test everywhere, not wherever its interpolated depth rounds nearer.
        applyPassState({.depth_test = true, .depth_func = GL_GREATER, .depth_write = false, .blend_over = true,
                        .depth_offset_units = -kCoplanarDepthOffsetUnits,
                        .viewport_width = res.width(), .viewport_height = res.height()});
        (*program)->use();
        for (std::size_t k = 0; k < order.size(); ++k)
            drawSurface(resources, frame.view, **program, resources.draws[order[k]], sorted[k] ? &sorted[k] : nullptr);
        resetSurfaceState();
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
