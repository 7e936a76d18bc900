// Strategies tiled and clustered: a light-culling pass on the CPU (engine/lighting/
// light_binning.h: every light whose padded bounds reach a tile or cluster is in its list,
// lists compacted with a prefix sum so none can overflow) followed by the deferred lighting
// pass looping over the pixel's cell list instead of every light.
//   light-culling: reads depth (the tiles' depth bounds, read back from the G-buffer) and the
//                  light list; writes light.cells (offset and count per cell) and
//                  light.indices (the lists).
//   lighting:      as deferred-naive, plus light.cells and light.indices.
#pragma once

#include "frame/frame_plan.h"
#include "frame/pass_graph.h"
#include "gl/buffer.h"
#include "gl/buffer_texture.h"
#include "lighting/light_binning.h"

#include <cstdint>

namespace gbr {

struct FrameContext;

// What the culling produced this frame, for --explain, --stats and the benchmark.
struct LightCullingStats {
    LightCulling culling = LightCulling::Cpu;  // where the lists were built (Cpu or Gpu)
    std::size_t cells = 0;
    std::size_t listed_pairs = 0;  // sum of the list lengths
    std::size_t max_list = 0;
    double average_list = 0.0;     // over cells that hold surfaces
    std::uint64_t oracle_pairs = 0;  // with RenderOptions::oracle: pairs reaching the cutoff
    bool oracle_counted = false;
};

// The lists themselves live across frames in the renderer (both grow as needed) as buffer
// textures, cells as RG32UI (offset, count) and indices as R32UI, imported into the graph as
// light.cells and light.indices (passes/frame_tables.h), which light-culling modifies.
struct LightListTables {
    gl::BufferTexture cells;
    gl::BufferTexture indices;
};

// What light-culling publishes besides the lists: the grid they were built on, for the
// lighting shader's cell lookup (the lighting pass after it reads this), and their statistics.
struct LightCullingResult {
    LightCullingStats stats;
    int tiles_x = 0, tiles_y = 0, slices = 1;
    double slice_scale = 0.0, slice_bias = 0.0;
    // GPU culling: per tile, how many lights its workgroup listed (kept across frames, grown
    // as needed), read back after the pass for the statistics above.
    gl::Buffer tile_listed;
};

// What --culling auto resolves to for a frame of `plan` (strategy tiled; clustered always culls
// on the CPU), from the measurements of docs/benchmarks.md ("Culling on the GPU").
LightCulling resolvedCulling(const RenderOptions& options, const FramePlan& plan);
// Whether strategy tiled lights in the compute shader (--culling gpu within its light limit)
// rather than in the fullscreen lighting pass over the CPU's lists.
bool tiledLightingOnTheGpu(const FrameContext& frame);

// `culling` is written by the light-culling pass when it runs and read by the lighting pass.
void addTiledPasses(PassGraph& graph, const FrameContext& frame, LightCullingResult& culling);
void addClusteredPasses(PassGraph& graph, const FrameContext& frame, LightCullingResult& culling);

}  // namespace gbr
