// Light lists per screen tile (tiled shading) and per cluster (tiles x exponential depth
// slices), built on the CPU from the padded bounds of lighting/light_bounds.h. Plain data:
// no GL. docs/light-culling.md describes the tests, the list layout and measured build times.
//
// Conventions, shared with the shaders that read the lists:
// - Lights are in view space (eye at the origin looking down -z); `depth` is -z_view, > 0 in
//   front of the eye.
// - Tiles are counted in window coordinates as gl_FragCoord sees them: origin at the lower
//   left, tile (tx, ty) covers pixels [tx * size, (tx + 1) * size) x [ty * size, ...),
//   clipped to the image; tile index = ty * tiles_x + tx.
// - Cluster index = (slice * tiles_y + ty) * tiles_x + tx; slice = ClusterGrid::sliceOf(depth).
// - Directional lights are never in a list: every pixel adds lights [0, LightList::unboundedEnd()) of
//   the light list first, then the indices of its list (which are into the same light list).
// - Lists hold light indices in ascending order, so a culled strategy sums the lights it
//   keeps in the same order as deferred-naive sums all of them.
#pragma once

#include "lighting/light_bounds.h"
#include "util/error.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace gbr {

// Every depth interval a cell covers is widened by this relative margin, so that the shaded
// points of a cell stay inside the cell the culler tested, whatever the rounding of the depth
// bounds (read back from the float depth buffer), of the G-buffer positions and of the
// shader's float log() in the slice formula (docs/light-culling.md, "Cells").
inline constexpr double kDepthPad = 1e-4;

// A range of view depths; empty (the default) when min > max, as for a tile with no geometry.
struct DepthRange {
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    bool empty() const { return !(min <= max); }
    void include(double depth) {
        min = std::fmin(min, depth);
        max = std::fmax(max, depth);
    }
};

struct TileGrid {
    int width = 0;        // pixels of the target being lit
    int height = 0;
    int tile_size = 16;   // pixels per tile side
    int tilesX() const { return (width + tile_size - 1) / tile_size; }
    int tilesY() const { return (height + tile_size - 1) / tile_size; }
    std::size_t tileCount() const { return std::size_t(tilesX()) * std::size_t(tilesY()); }
};

// Slice k covers depths [near (far/near)^(k/S), near (far/near)^((k+1)/S)). `near` and `far`
// must enclose every shaded depth: take them from the visible geometry's depth range (the
// camera's far plane may be infinite), with near > 0.
struct ClusterGrid {
    TileGrid tiles;
    int slices = 16;
    double near = 0.1;
    double far = 100.0;
    std::size_t clusterCount() const { return tiles.tileCount() * std::size_t(slices); }
    // The shader computes the slice as floor(log(max(depth, 1e-30)) * scale + bias) clamped to
    // [0, S - 1] with these two numbers (sliceOf is the same formula in double): depths below
    // near, zero and negative ones included, take slice 0, depths beyond far slice S - 1.
    double sliceScale() const { return slices / std::log(far / near); }
    double sliceBias() const { return -std::log(near) * sliceScale(); }
    int sliceOf(double depth) const;
    double sliceStart(int k) const;  // near (far / near)^(k / S); sliceStart(S) = far
};

// The lists, compacted by a prefix sum: cell i's lights are
// indices[offsets[i] .. offsets[i] + counts[i]). The flat array is exactly as long as the sum
// of the counts, so no list can overflow.
struct LightBins {
    std::vector<std::uint32_t> offsets;  // one per cell
    std::vector<std::uint32_t> counts;   // one per cell
    std::vector<std::uint32_t> indices;  // every list, cell after cell
    std::size_t cellCount() const { return counts.size(); }
    std::span<const std::uint32_t> list(std::size_t cell) const {
        return {indices.data() + offsets[cell], counts[cell]};
    }
};

struct BinningOptions {
    // More (cell, light) pairs than this are refused with an error instead of a huge
    // allocation (64 Mi pairs: 256 MiB of indices); the caller then shades without lists.
    std::size_t max_pairs = std::size_t(1) << 26;
    // Threads to bin on (each takes a contiguous share of the lights; the result does not
    // depend on the count).
    int threads = 1;
};

// `projection` is the view -> clip matrix the image was rendered with: perspective or
// orthographic, reversed-Z or not (render/view.h makeViewSetup); only its x, y and w rows are
// used. `tile_depths` holds each tile's depth range (tileCount() entries); an empty range
// gets an empty list. Lights that are directional or reach nothing are skipped.
// Error (Runtime) only for an invalid grid or when the pairs exceed options.max_pairs.
Result<LightBins> binLightsToTiles(std::span<const LightBounds> lights,
                                   const glm::dmat4& projection, const TileGrid& grid,
                                   std::span<const DepthRange> tile_depths,
                                   const BinningOptions& options = {});

// As above per cluster. `tile_depths` is optional: when given (tileCount() entries) each
// cluster is clipped to its tile's depth range, so clusters no pixel of their tile falls in
// get empty lists; when empty, every tile spans [grid.near, grid.far]. As the shader clamps
// the slice index, the first slice also holds a tile's depths below grid.near (zero and
// negative ones too) and the last its depths beyond grid.far.
Result<LightBins> binLightsToClusters(std::span<const LightBounds> lights,
                                      const glm::dmat4& projection, const ClusterGrid& grid,
                                      std::span<const DepthRange> tile_depths = {},
                                      const BinningOptions& options = {});

}  // namespace gbr
