// Strategies tiled and clustered: a light-culling pass on the CPU (engine/lighting/
// light_binning.h: every light whose padded bounds reach a tile or cluster is in its list,
// lists compacted with a prefix sum so none can overflow) followed by the deferred lighting
// pass looping over the pixel's cell list instead of every light.
//   light-culling: reads depth (the tiles' depth bounds, read back from the G-buffer) and the
//                  light list; writes light.cells (offset and count per cell) and
//                  light.indices (the lists).
//   lighting:      as deferred-naive, plus light.cells and light.indices.
#pragma once

#include "frame/pass_graph.h"
#include "gl/buffer_texture.h"
#include "lighting/light_binning.h"

#include <cstdint>

namespace gbr {

struct FrameContext;

// What the culling produced this frame, for --explain, --stats and the benchmark.
struct LightCullingStats {
    std::size_t cells = 0;
    std::size_t listed_pairs = 0;  // sum of the list lengths
    std::size_t max_list = 0;
    double average_list = 0.0;     // over cells that hold surfaces
    std::uint64_t oracle_pairs = 0;  // with RenderOptions::oracle: pairs reaching the cutoff
    bool oracle_counted = false;
};

// The lists of the last frame live here, across frames (both grow as needed), as buffer
// textures: cells as RG32UI (offset, count), indices as R32UI.
struct LightCullingBuffers {
    gl::BufferTexture cells;
    gl::BufferTexture indices;
    LightCullingStats stats;
    // The grid the lists were built on, for the lighting shader's cell lookup.
    int tiles_x = 0, tiles_y = 0, slices = 1;
    double slice_scale = 0.0, slice_bias = 0.0;
};

void addTiledPasses(PassGraph& graph, const FrameContext& frame);
void addClusteredPasses(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
