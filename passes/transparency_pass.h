// Forward transparency (SPEC 5): transparent surfaces, sorted back to front, blended "over"
// the linear HDR target, depth-tested against the opaque depth without writing it, lit by the
// same GLSL as the lighting pass (shaders/transparent.frag includes common/shading.glsl).
// Reads: transparent surfaces, lights, depth, HDR radiance. Writes: HDR radiance.
//
// Order (docs/pipeline.md): draws by the view depth of their bounding-box centre, farthest
// first; inside a non-planar mesh, triangles by the view depth of their centroid, farthest
// first, re-sorted on the CPU and re-uploaded every frame. Exact for separable layers; objects
// that interpenetrate, or triangles whose centroid order is not their visibility order, may
// composite in the wrong order where they overlap.
#pragma once

#include "frame/pass_graph.h"
#include "passes/scene_resources.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace gbr {

struct FrameContext;

void addTransparencyPass(PassGraph& graph, const FrameContext& frame);

// ---- the ordering, plain data (tested without GL) ----

// View-space depth (distance along the view axis, -z) of a point given in mesh space.
double viewDepth(const glm::dmat4& model_view, const glm::dvec3& local);

// Indices into `draws` of the transparent draws, farthest bounding-box centre first; ties by
// draw index, so the order never depends on the sort's implementation.
std::vector<std::size_t> transparentDrawOrder(const Scene& scene, const std::vector<SurfaceDraw>& draws,
                                              const glm::dmat4& view);

// A planar mesh never covers a pixel twice, so its triangle order does not matter.
bool meshIsPlanar(const Mesh& mesh);

// The mesh's index list with its triangles ordered farthest centroid first.
std::vector<std::uint32_t> trianglesBackToFront(const Mesh& mesh, const glm::dmat4& model_view);

}  // namespace gbr
