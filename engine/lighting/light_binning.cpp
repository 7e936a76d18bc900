#include "lighting/light_binning.h"

#include <algorithm>
#include <atomic>
#include <string>
#include <thread>

namespace gbr {

int ClusterGrid::sliceOf(double depth) const {
    if (!(depth > 0.0)) return 0;
    const double s = std::floor(std::log(depth) * sliceScale() + sliceBias());
    if (!(s >= 0.0)) return 0;
    return s >= double(slices - 1) ? slices - 1 : int(s);
}

double ClusterGrid::sliceStart(int k) const {
    if (k <= 0) return near;
    if (k >= slices) return far;
    return near * std::pow(far / near, double(k) / double(slices));
}

namespace {

// n.p + d >= 0 inside; n is unit length.
struct Plane {
    glm::dvec3 n{0.0};
    double d = 0.0;
    double at(const glm::dvec3& p) const { return glm::dot(n, p) + d; }
    Plane flipped() const { return {-n, -d}; }
};

Plane normalised(const glm::dvec4& v) {
    const double length = glm::length(glm::dvec3(v));
    return {glm::dvec3(v) / length, v.w / length};
}

glm::dvec4 row(const glm::dmat4& m, int i) { return {m[0][i], m[1][i], m[2][i], m[3][i]}; }

// A line of view-space points at depth d: origin + d * slope (for a perspective camera the
// lines through a tile corner meet at the eye; for an orthographic one they are parallel).
struct DepthLine {
    glm::dvec3 origin{0.0};
    glm::dvec3 slope{0.0};
    glm::dvec3 at(double depth) const { return origin + slope * depth; }
};

// The screen-space partition of view space that the tile grid induces for one projection:
// the planes between tile columns and rows and the lines through tile corners.
class TileGeometry {
public:
    TileGeometry(const glm::dmat4& projection, const TileGrid& grid)
        : grid_(grid), columns_(grid.tilesX() + 1), rows_(grid.tilesY() + 1) {
        const glm::dvec4 rx = row(projection, 0), ry = row(projection, 1),
                         rw = row(projection, 3);
        // ndc x >= X  <=>  clip_x - X clip_w >= 0 (clip_w > 0 in front of the eye).
        for (int i = 0; i < columns_; ++i) x_planes_.push_back(normalised(rx - ndcX(i) * rw));
        for (int j = 0; j < rows_; ++j) y_planes_.push_back(normalised(ry - ndcY(j) * rw));
        for (int j = 0; j < rows_; ++j)
            for (int i = 0; i < columns_; ++i)
                corners_.push_back(cornerLine(rx - ndcX(i) * rw, ry - ndcY(j) * rw));
        clip_rows_[0] = rx;
        clip_rows_[1] = ry;
        clip_rows_[2] = rw;
    }

    double ndcX(int column) const {
        return 2.0 * double(std::min(column * grid_.tile_size, grid_.width)) / grid_.width - 1.0;
    }
    double ndcY(int row_index) const {
        return 2.0 * double(std::min(row_index * grid_.tile_size, grid_.height)) / grid_.height -
               1.0;
    }
    const Plane& xPlane(int i) const { return x_planes_[std::size_t(i)]; }
    const Plane& yPlane(int j) const { return y_planes_[std::size_t(j)]; }
    const DepthLine& corner(int i, int j) const {
        return corners_[std::size_t(j) * std::size_t(columns_) + std::size_t(i)];
    }

    // The tiles a sphere can touch, as inclusive column and row ranges; false when none.
    // Its bounding box's corners project to a hull that contains its image (for w > 0); a box
    // reaching the eye's plane gives the whole screen.
    bool tileRange(const BoundingSphere& s, int& x0, int& x1, int& y0, int& y1) const {
        x0 = 0, x1 = grid_.tilesX() - 1, y0 = 0, y1 = grid_.tilesY() - 1;
        if (std::isinf(s.radius)) return true;
        double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x;
        double lo_y = lo_x, hi_y = hi_x;
        for (int k = 0; k < 8; ++k) {
            const glm::dvec4 p(s.centre.x + ((k & 1) ? s.radius : -s.radius),
                               s.centre.y + ((k & 2) ? s.radius : -s.radius),
                               s.centre.z + ((k & 4) ? s.radius : -s.radius), 1.0);
            const double w = glm::dot(clip_rows_[2], p);
            if (!(w > 1e-12 * (1.0 + std::fabs(p.z)))) return true;
            const double x = glm::dot(clip_rows_[0], p) / w, y = glm::dot(clip_rows_[1], p) / w;
            lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
            lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
        }
        if (hi_x < -1.0 || lo_x > 1.0 || hi_y < -1.0 || lo_y > 1.0) return false;
        const auto tile = [&](double ndc, int pixels, int last) {
            const double t = std::floor((ndc + 1.0) * 0.5 * pixels / grid_.tile_size);
            return int(std::clamp(t, 0.0, double(last)));
        };
        x0 = tile(lo_x, grid_.width, grid_.tilesX() - 1);
        x1 = tile(hi_x, grid_.width, grid_.tilesX() - 1);
        y0 = tile(lo_y, grid_.height, grid_.tilesY() - 1);
        y1 = tile(hi_y, grid_.height, grid_.tilesY() - 1);
        return true;
    }

private:
    // The view-space points with ndc x and y fixed (e = 0, f = 0 for e = row_x - X row_w,
    // f = row_y - Y row_w) at z = -depth: a 2x2 linear system in x, y, linear in depth.
    static DepthLine cornerLine(const glm::dvec4& e, const glm::dvec4& f) {
        const double det = e.x * f.y - e.y * f.x;
        DepthLine line;
        line.origin = {(-e.w * f.y + e.y * f.w) / det, (-e.x * f.w + f.x * e.w) / det, 0.0};
        line.slope = {(e.z * f.y - e.y * f.z) / det, (e.x * f.z - f.x * e.z) / det, -1.0};
        return line;
    }

    TileGrid grid_;
    int columns_, rows_;
    std::vector<Plane> x_planes_, y_planes_;
    std::vector<DepthLine> corners_;
    glm::dvec4 clip_rows_[3];
};

// A lower bound on the distance from c to the wedge {a >= 0, b >= 0} when c is outside both
// planes (sa = a(c) < 0, sb = b(c) < 0); exact for the wedge: the closest point is c's
// projection on one plane when that projection satisfies the other, else on their common line.
// The cell lies inside every such wedge, so a sphere farther than this misses the cell.
double wedgeDistance(const Plane& a, const Plane& b, double sa, double sb) {
    const double k = glm::dot(a.n, b.n);
    if (sb - sa * k >= 0.0) return -sa;
    if (sa - sb * k >= 0.0) return -sb;
    const double det = 1.0 - k * k;
    if (det < 1e-12) return std::max(-sa, -sb);
    const double alpha = (sa - k * sb) / det, beta = (sb - k * sa) / det;
    return std::sqrt(std::max(0.0, alpha * alpha + beta * beta + 2.0 * alpha * beta * k));
}

// A cell prepared once per call: its (padded) depth interval and the bounding box of its
// eight corners. Empty when no shaded point can fall in it.
struct CellBox {
    double d0 = 1.0, d1 = 0.0;
    glm::dvec3 lo{0.0}, hi{0.0};
    bool empty() const { return !(d0 <= d1); }
};

CellBox makeCellBox(const TileGeometry& g, int tx, int ty, double d0, double d1) {
    CellBox cell;
    cell.d0 = d0;
    cell.d1 = d1;
    if (cell.empty()) return cell;
    cell.lo = glm::dvec3(std::numeric_limits<double>::infinity());
    cell.hi = -cell.lo;
    for (int k = 0; k < 4; ++k) {
        const DepthLine& line = g.corner(tx + (k & 1), ty + (k >> 1));
        for (double d : {d0, d1}) {
            const glm::dvec3 p = line.at(d);
            cell.lo = glm::min(cell.lo, p);
            cell.hi = glm::max(cell.hi, p);
        }
    }
    return cell;
}

// Conservative: false only when the cone misses the cell's bounding sphere (the test of
// Bart Wronski's "cull that cone!", 2017), so only when it misses the cell.
bool coneMeetsBox(const BoundingCone& cone, const CellBox& cell) {
    const glm::dvec3 centre = 0.5 * (cell.lo + cell.hi);
    const double radius = 0.5 * glm::length(cell.hi - cell.lo);
    const glm::dvec3 v = centre - cone.apex;
    const double along = glm::dot(v, cone.axis);
    const double across = std::sqrt(std::max(0.0, glm::dot(v, v) - along * along));
    if (along < -radius || along > cone.length + radius) return false;
    return across * cone.cos_angle - along * cone.sin_angle <= radius;
}

bool sphereMeetsBox(const BoundingSphere& s, const CellBox& cell) {
    const glm::dvec3 outside = glm::max(cell.lo - s.centre, 0.0) + glm::max(s.centre - cell.hi, 0.0);
    return glm::dot(outside, outside) <= s.radius * s.radius;
}

// Cells are numbered in 32 bits, and their offset and count arrays must stay small.
constexpr std::size_t kMaxCells = std::size_t(1) << 26;

Result<void> checkGrid(const TileGrid& grid, int slices) {
    if (grid.width < 1 || grid.height < 1 || grid.width > kMaxImageSide ||
        grid.height > kMaxImageSide || grid.tile_size < 1 ||
        grid.tileCount() * std::size_t(std::max(slices, 1)) > kMaxCells)
        return runtimeError("light binning: invalid grid " + std::to_string(grid.width) + "x" +
                            std::to_string(grid.height) + " with tiles of " +
                            std::to_string(grid.tile_size) + " pixels and " +
                            std::to_string(slices) + " slices");
    return {};
}

DepthRange padded(const DepthRange& r) {
    return {r.min * (1.0 - kDepthPad), r.max * (1.0 + kDepthPad)};
}

// The same for a range that may reach zero or below (depths behind the eye); equal to
// padded() for positive ranges.
DepthRange paddedSigned(const DepthRange& r) {
    return {r.min * (r.min >= 0.0 ? 1.0 - kDepthPad : 1.0 + kDepthPad),
            r.max * (r.max >= 0.0 ? 1.0 + kDepthPad : 1.0 - kDepthPad)};
}

// Tiles or clusters: `slices` depth cells per tile (1 for tiles), numbered
// slice * tiles + tile in the output. The boxes are stored tile after tile, so a light's walk
// through one tile's slices reads adjacent memory, and each tile keeps the range of its
// non-empty slices, so empty ones are not even read.
class CellGrid {
public:
    CellGrid(const TileGeometry& tile_geometry, const TileGrid& tiles, int slice_count)
        : geometry(tile_geometry), tiles_x(tiles.tilesX()), tiles_y(tiles.tilesY()),
          tile_count(tiles.tileCount()), slices(slice_count),
          boxes(tile_count * std::size_t(slice_count)), first_slice(tile_count, slice_count),
          last_slice(tile_count, -1) {}

    const TileGeometry& geometry;
    int tiles_x, tiles_y;
    std::size_t tile_count;
    int slices;
    std::vector<CellBox> boxes;  // index tile * slices + slice
    std::vector<int> first_slice, last_slice;  // per tile, its non-empty slices
    const ClusterGrid* clusters = nullptr;  // null: one slice per tile

    std::size_t cellCount() const { return boxes.size(); }
    void setBox(std::size_t tile, int slice, const CellBox& box) {
        boxes[tile * std::size_t(slices) + std::size_t(slice)] = box;
        if (box.empty()) return;
        first_slice[tile] = std::min(first_slice[tile], slice);
        last_slice[tile] = std::max(last_slice[tile], slice);
    }

    void sliceRange(double d0, double d1, int& k0, int& k1) const {
        if (!clusters) {
            k0 = k1 = 0;
            return;
        }
        // Slices are widened by kDepthPad, so a neighbour may hold the interval's ends.
        k0 = clusters->sliceOf(d0 * (1.0 - 2.0 * kDepthPad));
        k1 = clusters->sliceOf(d1 * (1.0 + 2.0 * kDepthPad));
    }
};

// Pairs (cell << 32 | light) of one thread, in light order.
using Pairs = std::vector<std::uint64_t>;

// Appends the cells of one light. The side planes' distances are computed once per column
// and row; a cell then costs its two depth planes, the wedge refinements near its edges, its
// box and, for spots, the cone. Returns false when the pair budget is spent.
bool binOneLight(const LightBounds& light, std::uint32_t index, const CellGrid& grid,
                 Pairs& out, std::atomic<std::size_t>& budget) {
    const BoundingSphere& s = light.sphere;
    const double r = s.radius;
    const bool everywhere = std::isinf(r);
    int x0, x1, y0, y1;
    if (!grid.geometry.tileRange(s, x0, x1, y0, y1)) return true;
    const double centre_depth = -s.centre.z;
    int k0 = 0, k1 = grid.slices - 1;
    if (!everywhere) grid.sliceRange(centre_depth - r, centre_depth + r, k0, k1);
    thread_local std::vector<double> sx, sy;
    sx.resize(std::size_t(x1 - x0 + 2));
    sy.resize(std::size_t(y1 - y0 + 2));
    for (int i = x0; i <= x1 + 1; ++i) sx[std::size_t(i - x0)] = grid.geometry.xPlane(i).at(s.centre);
    for (int j = y0; j <= y1 + 1; ++j) sy[std::size_t(j - y0)] = grid.geometry.yPlane(j).at(s.centre);
    std::size_t added = 0;
    for (int ty = y0; ty <= y1; ++ty) {
        const double bottom = sy[std::size_t(ty - y0)], top = -sy[std::size_t(ty - y0 + 1)];
        if (!everywhere && (bottom < -r || top < -r)) continue;
        // The plane the centre is farthest outside of, with that distance: a centre behind the
        // eye can be outside both planes of a row (the row its mirror image projects into).
        const double y_dist = std::min(bottom, top);
        const Plane y_side = bottom <= top ? grid.geometry.yPlane(ty) : grid.geometry.yPlane(ty + 1).flipped();
        for (int tx = x0; tx <= x1; ++tx) {
            const double left = sx[std::size_t(tx - x0)], right = -sx[std::size_t(tx - x0 + 1)];
            double x_dist = std::min(left, right);
            Plane x_side;
            if (!everywhere) {
                if (left < -r || right < -r) continue;
                x_side = left <= right ? grid.geometry.xPlane(tx) : grid.geometry.xPlane(tx + 1).flipped();
                if (x_dist < 0.0 && y_dist < 0.0 && wedgeDistance(x_side, y_side, x_dist, y_dist) > r)
                    continue;
            }
            const std::size_t tile = std::size_t(ty) * std::size_t(grid.tiles_x) + std::size_t(tx);
            const int last = std::min(k1, grid.last_slice[tile]);
            for (int k = std::max(k0, grid.first_slice[tile]); k <= last; ++k) {
                const CellBox& box = grid.boxes[tile * std::size_t(grid.slices) + std::size_t(k)];
                if (box.empty()) continue;
                const std::size_t cell = std::size_t(k) * grid.tile_count + tile;
                if (!everywhere) {
                    const double near = centre_depth - box.d0, far = box.d1 - centre_depth;
                    if (near < -r || far < -r) continue;
                    const double z_dist = std::min(near, far);
                    if (z_dist < 0.0) {
                        const Plane z_side = near < 0.0 ? Plane{{0.0, 0.0, -1.0}, -box.d0}
                                                        : Plane{{0.0, 0.0, 1.0}, box.d1};
                        if (x_dist < 0.0 && wedgeDistance(x_side, z_side, x_dist, z_dist) > r) continue;
                        if (y_dist < 0.0 && wedgeDistance(y_side, z_side, y_dist, z_dist) > r) continue;
                    }
                    if (!sphereMeetsBox(s, box)) continue;
                }
                if (light.has_cone && !coneMeetsBox(light.cone, box)) continue;
                out.push_back((std::uint64_t(cell) << 32) | index);
                if (++added == 1024) {
                    if (budget.fetch_sub(added) < added) return false;
                    added = 0;
                }
            }
        }
    }
    return budget.fetch_sub(added) >= added;
}

// Bins every light on `threads` threads (each a contiguous share of the lights, so the
// per-thread pair lists concatenate in light order) and compacts the pairs by a counting sort
// on the cell, which keeps every list ascending.
Result<LightBins> binAll(std::span<const LightBounds> lights, const CellGrid& grid,
                         const BinningOptions& options) {
    const std::size_t max_pairs = std::min<std::size_t>(options.max_pairs, UINT32_MAX);
    std::atomic<std::size_t> budget(max_pairs);
    std::atomic<bool> overflow(false);
    const std::size_t threads = std::clamp<std::size_t>(std::size_t(std::max(options.threads, 1)), 1,
                                                        std::max<std::size_t>(1, lights.size() / 256));
    std::vector<Pairs> pairs(threads);
    const auto work = [&](std::size_t t) {
        const std::size_t begin = lights.size() * t / threads, end = lights.size() * (t + 1) / threads;
        for (std::size_t i = begin; i < end && !overflow.load(std::memory_order_relaxed); ++i) {
            if (!lights[i].bounded()) continue;
            if (!binOneLight(lights[i], std::uint32_t(i), grid, pairs[t], budget)) overflow = true;
        }
    };
    std::vector<std::thread> helpers;
    for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(work, t);
    work(0);
    for (std::thread& helper : helpers) helper.join();
    if (overflow)
        return runtimeError("light binning: more than " + std::to_string(max_pairs) +
                            " light-cell pairs; shading without light lists");

    const std::size_t cells = grid.cellCount();
    LightBins bins;
    bins.counts.assign(cells, 0);
    bins.offsets.assign(cells, 0);
    std::size_t total = 0;
    for (const Pairs& part : pairs) {
        total += part.size();
        for (std::uint64_t pair : part) ++bins.counts[pair >> 32];
    }
    std::uint32_t running = 0;
    for (std::size_t i = 0; i < cells; ++i) {
        bins.offsets[i] = running;
        running += bins.counts[i];
    }
    bins.indices.resize(total);
    std::vector<std::uint32_t> cursor = bins.offsets;
    for (const Pairs& part : pairs)
        for (std::uint64_t pair : part)
            bins.indices[cursor[pair >> 32]++] = std::uint32_t(pair & 0xffffffffu);
    return bins;
}

}  // namespace

Result<LightBins> binLightsToTiles(std::span<const LightBounds> lights,
                                   const glm::dmat4& projection, const TileGrid& grid,
                                   std::span<const DepthRange> tile_depths,
                                   const BinningOptions& options) {
    if (auto valid = checkGrid(grid, 1); !valid) return std::unexpected(valid.error());
    if (tile_depths.size() != grid.tileCount())
        return runtimeError("light binning: " + std::to_string(tile_depths.size()) +
                            " tile depth ranges for " + std::to_string(grid.tileCount()) +
                            " tiles");
    const TileGeometry geometry(projection, grid);
    CellGrid cells(geometry, grid, 1);
    for (int ty = 0; ty < grid.tilesY(); ++ty)
        for (int tx = 0; tx < grid.tilesX(); ++tx) {
            const std::size_t tile = std::size_t(ty) * grid.tilesX() + std::size_t(tx);
            if (tile_depths[tile].empty()) continue;
            const DepthRange d = paddedSigned(tile_depths[tile]);
            cells.setBox(tile, 0, makeCellBox(geometry, tx, ty, d.min, d.max));
        }
    return binAll(lights, cells, options);
}

Result<LightBins> binLightsToClusters(std::span<const LightBounds> lights,
                                      const glm::dmat4& projection, const ClusterGrid& grid,
                                      std::span<const DepthRange> tile_depths,
                                      const BinningOptions& options) {
    if (auto valid = checkGrid(grid.tiles, grid.slices); !valid)
        return std::unexpected(valid.error());
    if (grid.slices < 1 || grid.slices > 4096 || !(grid.near > 0.0) || !(grid.far > grid.near) ||
        std::isinf(grid.far))
        return runtimeError("light binning: invalid cluster slicing (" +
                            std::to_string(grid.slices) + " slices from depth " +
                            std::to_string(grid.near) + " to " + std::to_string(grid.far) + ")");
    if (!tile_depths.empty() && tile_depths.size() != grid.tiles.tileCount())
        return runtimeError("light binning: " + std::to_string(tile_depths.size()) +
                            " tile depth ranges for " + std::to_string(grid.tiles.tileCount()) +
                            " tiles");
    const TileGeometry geometry(projection, grid.tiles);
    CellGrid cells(geometry, grid.tiles, grid.slices);
    cells.clusters = &grid;
    // The shader clamps the slice index, so the first slice holds every depth below the
    // second's start and the last every depth beyond its own start: a tile's depths outside
    // [near, far] (an orthographic camera's near plane lets geometry through up to a depth
    // step behind it, even behind the eye, where log() has no value) belong to those two.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (int ty = 0; ty < grid.tiles.tilesY(); ++ty)
        for (int tx = 0; tx < grid.tiles.tilesX(); ++tx) {
            const std::size_t tile = std::size_t(ty) * grid.tiles.tilesX() + std::size_t(tx);
            DepthRange range = padded({grid.near, grid.far});
            if (!tile_depths.empty()) {
                if (tile_depths[tile].empty()) continue;
                range = paddedSigned(tile_depths[tile]);
            }
            for (int k = 0; k < grid.slices; ++k) {
                DepthRange slice = padded({grid.sliceStart(k), grid.sliceStart(k + 1)});
                if (k == 0) slice.min = -kInf;
                if (k == grid.slices - 1) slice.max = kInf;
                const double d0 = std::max(slice.min, range.min), d1 = std::min(slice.max, range.max);
                if (d0 <= d1) cells.setBox(tile, k, makeCellBox(geometry, tx, ty, d0, d1));
            }
        }
    return binAll(lights, cells, options);
}

}  // namespace gbr
