// Tile and cluster light lists (lighting/light_binning.h) against brute force on random
// scenes: every light whose exact (unpadded) reach touches a point of a tile or cluster must
// be in that cell's list. The cells' points are sampled densely (corners, edges, faces and the
// inside) and mapped to view space through glm::inverse of the projection, independently of
// the culler's own plane and corner arithmetic. Each test prints the lists' mean length
// beside the mean count of lights that reached a sample (a lower bound on the exact count).
#include "lighting/light_binning.h"

#include "scene/light_generator.h"
#include "unit/test_view_matrices.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gbr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using test::orthographic;
using test::perspective;

// The view-space point seen at window position (x, y) (pixels, lower-left origin) at `depth`:
// the view ray through two unprojected points, cut at z = -depth.
glm::dvec3 viewPoint(const glm::dmat4& inverse_projection, const TileGrid& grid, double x,
                     double y, double depth) {
    const glm::dvec2 ndc(2.0 * x / grid.width - 1.0, 2.0 * y / grid.height - 1.0);
    const auto unproject = [&](double z) {
        const glm::dvec4 p = inverse_projection * glm::dvec4(ndc, z, 1.0);
        return glm::dvec3(p) / p.w;
    };
    const glm::dvec3 a = unproject(0.5), b = unproject(0.25);
    const double t = (-depth - a.z) / (b.z - a.z);
    return a + (b - a) * t;
}

struct TestLight {
    Light light;     // view space
    double reach;    // exact, unpadded
};

// Does the light's exact region (SPEC 4.4 reach, spot cone) hold p?
bool reaches(const TestLight& t, const glm::dvec3& p) {
    const glm::dvec3 v = p - t.light.position;
    const double d = glm::length(v);
    if (d > t.reach) return false;
    if (t.light.type != LightType::Spot || d == 0.0) return true;
    return glm::dot(v, t.light.direction) >= d * std::cos(glm::radians(t.light.cutoff_deg));
}

// Hundreds of lights around and inside the view, some behind the eye, some crossing the
// near plane; reach from a range or from the cutoff; a few directional lights.
std::vector<TestLight> randomLights(std::uint64_t seed, int count, double eps, double depth_scale) {
    SplitMix64 random(seed);
    const auto between = [&](double a, double b) { return a + (b - a) * random.nextUnit(); };
    std::vector<TestLight> lights;
    for (int i = 0; i < count; ++i) {
        Light light;
        const double kind = random.nextUnit();
        light.type = kind < 0.05 ? LightType::Directional : kind < 0.55 ? LightType::Point : LightType::Spot;
        const double depth = between(-0.1, 1.1) * depth_scale;
        light.position = {between(-0.8, 0.8) * depth + between(-1, 1), between(-0.5, 0.5) * depth,
                          -depth};
        light.intensity = glm::dvec3(between(0.0005, 0.02));
        light.attenuation = {1.0, 0.0, 1.0};
        if (random.nextUnit() < 0.5) light.range = between(0.05, 0.25) * depth_scale;
        light.direction = glm::normalize(glm::dvec3(between(-1, 1), between(-1, 1), between(-1, 1)));
        light.cutoff_deg = between(3.0, 90.0);
        lights.push_back({light, lightReach(light, eps)});
    }
    return lights;
}

std::vector<LightBounds> boundsOf(const std::vector<TestLight>& lights, double eps) {
    std::vector<LightBounds> bounds;
    for (const TestLight& t : lights) bounds.push_back(lightBounds(t.light, eps));
    return bounds;
}

// Sample positions in [0, 1]: both ends and inner points, so corners, edges and faces of
// every cell are probed as well as its inside.
std::vector<double> fractions(SplitMix64& random, int inner) {
    std::vector<double> f = {0.0, 1.0, 0.5};
    for (int i = 0; i < inner; ++i) f.push_back(random.nextUnit());
    return f;
}

// A cell's region: a pixel rectangle and a depth interval.
struct Region {
    double x0, x1, y0, y1, d0, d1;
};

Region tileRegion(const TileGrid& grid, int tx, int ty, double d0, double d1) {
    return {double(tx * grid.tile_size), double(std::min((tx + 1) * grid.tile_size, grid.width)),
            double(ty * grid.tile_size), double(std::min((ty + 1) * grid.tile_size, grid.height)),
            d0, d1};
}

struct Tally {
    double listed = 0;   // sum of list lengths
    double reached = 0;  // sum of lights that reached a sample
    std::size_t cells = 0;
    std::size_t missing = 0;
};

// Checks one cell: every light reaching a sample point is in `list` (ascending).
void checkCell(const Region& region, std::span<const std::uint32_t> list,
               const std::vector<TestLight>& lights, const glm::dmat4& inverse_projection,
               const TileGrid& grid, SplitMix64& random, Tally& tally) {
    ASSERT_TRUE(std::is_sorted(list.begin(), list.end()));
    const auto at = [&](double a, double b, double c) {
        return viewPoint(inverse_projection, grid, region.x0 + a * (region.x1 - region.x0),
                         region.y0 + b * (region.y1 - region.y0),
                         region.d0 + c * (region.d1 - region.d0));
    };
    // Only lights whose reach meets the sphere around the cell's corners can reach it (the
    // cell is convex): the others are skipped to keep the test fast.
    glm::dvec3 corners[8], centre(0.0);
    for (int k = 0; k < 8; ++k) centre += (corners[k] = at(k & 1, (k >> 1) & 1, k >> 2)) / 8.0;
    double radius = 0.0;
    for (const glm::dvec3& c : corners) radius = std::max(radius, glm::length(c - centre));
    std::vector<std::size_t> near_cell;
    for (std::size_t i = 0; i < lights.size(); ++i)
        if (lights[i].light.type != LightType::Directional &&
            glm::length(lights[i].light.position - centre) <= lights[i].reach + radius * (1 + 1e-9))
            near_cell.push_back(i);
    std::vector<bool> seen(lights.size(), false);
    const auto fx = fractions(random, 4), fy = fractions(random, 4), fd = fractions(random, 6);
    for (double a : fx)
        for (double b : fy)
            for (double c : fd) {
                const glm::dvec3 p = at(a, b, c);
                for (std::size_t i : near_cell)
                    if (!seen[i] && reaches(lights[i], p)) seen[i] = true;
            }
    std::size_t reached = 0;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (!seen[i]) continue;
        ++reached;
        if (!std::binary_search(list.begin(), list.end(), std::uint32_t(i))) {
            ++tally.missing;
            ADD_FAILURE() << "light " << i << " reaches the cell (pixels " << region.x0 << ".."
                          << region.x1 << " x " << region.y0 << ".." << region.y1 << ", depth "
                          << region.d0 << ".." << region.d1 << ") but is not in its list";
        }
    }
    for (std::uint32_t i : list)
        EXPECT_NE(lights[i].light.type, LightType::Directional) << "directional lights are never listed";
    tally.listed += double(list.size());
    tally.reached += double(reached);
    ++tally.cells;
}

void checkLayout(const LightBins& bins, std::size_t cells) {
    ASSERT_EQ(bins.cellCount(), cells);
    ASSERT_EQ(bins.offsets.size(), cells);
    std::size_t running = 0;
    for (std::size_t i = 0; i < cells; ++i) {
        ASSERT_EQ(bins.offsets[i], running) << "offsets are the prefix sum of the counts";
        running += bins.counts[i];
    }
    EXPECT_EQ(bins.indices.size(), running) << "the flat array holds exactly the lists";
}

void report(const char* what, const Tally& t) {
    std::printf("[ efficiency ] %s: %zu cells, mean list %.2f, mean lights reaching a sample %.2f"
                " (ratio %.2f)\n",
                what, t.cells, t.listed / double(t.cells), t.reached / double(t.cells),
                t.listed > 0 ? t.reached / t.listed : 1.0);
}

struct TestCamera {
    const char* name;
    glm::dmat4 projection;
    double depth_scale;  // where the lights and geometry are
};

std::vector<TestCamera> cameras(const TileGrid& grid) {
    const double aspect = double(grid.width) / grid.height;
    return {{"perspective", perspective(60.0, aspect, 0.1, 100.0), 40.0},
            {"perspective, infinite far", perspective(75.0, aspect, 0.05, kInf), 40.0},
            {"orthographic", orthographic(8.0, aspect, 0.1, 100.0), 40.0}};
}

std::vector<DepthRange> randomTileDepths(const TileGrid& grid, double depth_scale, SplitMix64& random) {
    std::vector<DepthRange> depths(grid.tileCount());
    for (DepthRange& r : depths) {
        if (random.nextUnit() < 0.1) continue;  // a tile with no geometry
        r.min = depth_scale * (0.02 + 0.9 * random.nextUnit());
        r.max = r.min + depth_scale * 0.5 * random.nextUnit() * random.nextUnit();
    }
    return depths;
}

TEST(LightBinning, TilesHoldEveryLightThatReachesThem) {
    for (const TileGrid grid : {TileGrid{160, 96, 16}, TileGrid{150, 90, 16}, TileGrid{97, 61, 8}}) {
        for (const TestCamera& camera : cameras(grid)) {
            SCOPED_TRACE(std::string(camera.name) + " " + std::to_string(grid.width) + "x" +
                         std::to_string(grid.height));
            SplitMix64 random(grid.width * 7 + 1);
            const double eps = 1e-3;
            const auto lights = randomLights(11 + grid.width, 300, eps, camera.depth_scale);
            const auto bounds = boundsOf(lights, eps);
            const auto depths = randomTileDepths(grid, camera.depth_scale, random);
            const auto bins = binLightsToTiles(bounds, camera.projection, grid, depths);
            ASSERT_TRUE(bins.has_value()) << bins.error().message;
            checkLayout(*bins, grid.tileCount());
            const glm::dmat4 inverse = glm::inverse(camera.projection);
            Tally tally;
            for (int ty = 0; ty < grid.tilesY(); ++ty)
                for (int tx = 0; tx < grid.tilesX(); ++tx) {
                    const std::size_t tile = std::size_t(ty) * grid.tilesX() + tx;
                    if (depths[tile].empty()) {
                        EXPECT_EQ(bins->counts[tile], 0u) << "a tile without geometry lights nothing";
                        continue;
                    }
                    checkCell(tileRegion(grid, tx, ty, depths[tile].min, depths[tile].max),
                              bins->list(tile), lights, inverse, grid, random, tally);
                }
            EXPECT_EQ(tally.missing, 0u);
            report((std::string("tiles, ") + camera.name).c_str(), tally);
        }
    }
}

void checkClusters(const ClusterGrid& grid, const glm::dmat4& projection,
                   const std::vector<TestLight>& lights, std::span<const DepthRange> depths,
                   SplitMix64& random, const char* what) {
    const auto bins = binLightsToClusters(boundsOf(lights, 1e-3), projection, grid, depths);
    ASSERT_TRUE(bins.has_value()) << bins.error().message;
    checkLayout(*bins, grid.clusterCount());
    const glm::dmat4 inverse = glm::inverse(projection);
    const TileGrid& tiles = grid.tiles;
    Tally tally;
    for (int k = 0; k < grid.slices; ++k)
        for (int ty = 0; ty < tiles.tilesY(); ++ty)
            for (int tx = 0; tx < tiles.tilesX(); ++tx) {
                const std::size_t tile = std::size_t(ty) * tiles.tilesX() + tx;
                const std::size_t cluster = std::size_t(k) * tiles.tileCount() + tile;
                double d0 = grid.sliceStart(k), d1 = grid.sliceStart(k + 1);
                if (!depths.empty()) {
                    // The shader clamps the slice: the first and last slices also hold the
                    // tile's depths below near and beyond far.
                    d0 = k == 0 ? depths[tile].min : std::max(d0, depths[tile].min);
                    d1 = k == grid.slices - 1 ? depths[tile].max : std::min(d1, depths[tile].max);
                }
                if (d0 > d1) continue;  // no pixel of the tile falls in this slice
                checkCell(tileRegion(tiles, tx, ty, d0, d1), bins->list(cluster), lights,
                          inverse, tiles, random, tally);
            }
    EXPECT_EQ(tally.missing, 0u);
    report(what, tally);
}

TEST(LightBinning, ClustersHoldEveryLightThatReachesThem) {
    const TileGrid tiles{160, 96, 16};
    for (const TestCamera& camera : cameras(tiles)) {
        for (int slices : {16, 24}) {
            SCOPED_TRACE(std::string(camera.name) + ", " + std::to_string(slices) + " slices");
            SplitMix64 random(slices);
            const auto lights = randomLights(100 + slices, 300, 1e-3, camera.depth_scale);
            // The visible depth range, as the renderer would pass it.
            const ClusterGrid grid{tiles, slices, 0.02 * camera.depth_scale, 1.5 * camera.depth_scale};
            checkClusters(grid, camera.projection, lights, {}, random,
                          (std::string("clusters, ") + camera.name + ", " + std::to_string(slices) + " slices").c_str());
            // Clipped to random tile depth ranges inside [near, far].
            auto depths = randomTileDepths(tiles, camera.depth_scale, random);
            for (DepthRange& r : depths)
                if (!r.empty()) r = {std::max(r.min, grid.near), std::min(r.max, grid.far)};
            checkClusters(grid, camera.projection, lights, depths, random,
                          (std::string("clusters with tile depths, ") + camera.name + ", " +
                           std::to_string(slices) + " slices").c_str());
        }
    }
}

// A sphere whose centre lies behind the eye but that reaches into the view: the centre is
// then outside both planes of the tile column (or row) its mirror image projects into, and
// the edge refinement must measure the distance to the plane it is farthest outside of. The
// external check's case: point lights 2.5 m behind the eye, range 5, the near geometry at
// the bottom of the image; here a 3 x 3 grid of such lights (8 misses in clusters without
// the rule), tiles and clusters, with the cutoff (1e-3) and without (0, the range alone
// bounds them).
TEST(LightBinning, SpheresFromBehindTheEyeReachTheirCells) {
    const TileGrid tiles{160, 90, 16};
    const glm::dmat4 projection = perspective(60.0, 160.0 / 90.0, 0.1, 100.0);
    for (double eps : {1e-3, 0.0}) {
        SCOPED_TRACE("cutoff " + std::to_string(eps));
        std::vector<TestLight> lights;
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j) {
                Light light;
                light.position = {1.6 * i, 1.6 * j, 2.5};
                light.intensity = glm::dvec3(0.05);
                light.range = 5.0;
                lights.push_back({light, lightReach(light, eps)});
            }
        std::vector<LightBounds> bounds;
        for (const TestLight& t : lights) bounds.push_back(lightBounds(t.light, eps));
        const std::vector<DepthRange> depths(tiles.tileCount(), DepthRange{0.5, 3.0});
        const auto bins = binLightsToTiles(bounds, projection, tiles, depths);
        ASSERT_TRUE(bins.has_value()) << bins.error().message;
        const glm::dmat4 inverse = glm::inverse(projection);
        SplitMix64 random(5);
        Tally tally;
        for (int ty = 0; ty < tiles.tilesY(); ++ty)
            for (int tx = 0; tx < tiles.tilesX(); ++tx)
                checkCell(tileRegion(tiles, tx, ty, 0.5, 3.0), bins->list(std::size_t(ty) * tiles.tilesX() + tx),
                          lights, inverse, tiles, random, tally);
        EXPECT_EQ(tally.missing, 0u) << "tiles";
        const ClusterGrid clusters{tiles, 16, 0.5, 3.0};
        const auto cluster_bins = binLightsToClusters(bounds, projection, clusters, depths);
        ASSERT_TRUE(cluster_bins.has_value()) << cluster_bins.error().message;
        Tally cluster_tally;
        for (int k = 0; k < clusters.slices; ++k)
            for (int ty = 0; ty < tiles.tilesY(); ++ty)
                for (int tx = 0; tx < tiles.tilesX(); ++tx)
                    checkCell(tileRegion(tiles, tx, ty, clusters.sliceStart(k), clusters.sliceStart(k + 1)),
                              cluster_bins->list((std::size_t(k) * tiles.tilesY() + ty) * tiles.tilesX() + tx),
                              lights, inverse, tiles, random, cluster_tally);
        EXPECT_EQ(cluster_tally.missing, 0u) << "clusters";
    }
}

// Tile depths beyond the slicing's [near, far]: an orthographic camera's near plane lets
// geometry through up to a depth step behind it, behind the eye too (negative depths), and the
// renderer clamps near to 1e-6; the shader then takes slice 0 (or S - 1). Lights behind the
// eye's plane reach those depths; the first and last slices must hold them.
TEST(LightBinning, ClampedSlicesHoldDepthsBeyondNearAndFar) {
    const TileGrid tiles{160, 96, 16};
    const double aspect = 160.0 / 96.0;
    const glm::dmat4 ortho = orthographic(8.0, aspect, 0.1, 100.0);
    SplitMix64 random(3);
    auto lights = randomLights(41, 300, 1e-3, 40.0);
    for (TestLight& t : lights) t.light.position.z += 6.0;  // a share of them behind the eye's plane
    const ClusterGrid grid{tiles, 16, 2.0, 30.0};
    auto depths = randomTileDepths(tiles, 40.0, random);
    for (DepthRange& r : depths)
        if (!r.empty()) r.min -= 4.0;  // from 4 m behind the eye on
    checkClusters(grid, ortho, lights, depths, random, "clusters, orthographic, depths behind the eye and beyond far");
    // Perspective: depths before near and beyond far, all in front of the eye.
    const glm::dmat4 persp = perspective(60.0, aspect, 0.1, 100.0);
    for (DepthRange& r : depths)
        if (!r.empty()) r.min = 0.5 + 0.5 * random.nextUnit();
    checkClusters(grid, persp, randomLights(42, 300, 1e-3, 40.0), depths, random,
                  "clusters, perspective, depths before near and beyond far");
}

TEST(LightBinning, ThreadsGiveTheSameLists) {
    const TileGrid tiles{160, 96, 8};
    const auto lights = randomLights(77, 2000, 1e-3, 40.0);
    const auto bounds = boundsOf(lights, 1e-3);
    const glm::dmat4 projection = perspective(60.0, 160.0 / 96.0, 0.1, 100.0);
    const ClusterGrid grid{tiles, 24, 0.8, 60.0};
    const auto one = binLightsToClusters(bounds, projection, grid, {}, BinningOptions{1u << 26, 1});
    const auto two = binLightsToClusters(bounds, projection, grid, {}, BinningOptions{1u << 26, 2});
    const auto three = binLightsToClusters(bounds, projection, grid, {}, BinningOptions{1u << 26, 3});
    ASSERT_TRUE(one && two && three);
    EXPECT_FALSE(one->indices.empty());
    EXPECT_EQ(one->indices, two->indices);
    EXPECT_EQ(one->counts, two->counts);
    EXPECT_EQ(one->indices, three->indices);
    const auto refused = binLightsToClusters(bounds, projection, grid, {}, BinningOptions{5000, 2});
    EXPECT_FALSE(refused.has_value()) << "the pair budget is shared by the threads";
}

TEST(LightBinning, SliceFormulaMatchesTheSliceBounds) {
    const ClusterGrid grid{TileGrid{64, 64, 16}, 24, 0.25, 400.0};
    EXPECT_DOUBLE_EQ(grid.sliceStart(0), 0.25);
    EXPECT_DOUBLE_EQ(grid.sliceStart(24), 400.0);
    for (int k = 0; k < 24; ++k) {
        const double start = grid.sliceStart(k), end = grid.sliceStart(k + 1);
        EXPECT_NEAR(end / start, std::pow(1600.0, 1.0 / 24.0), 1e-12) << "exponential slices";
        EXPECT_EQ(grid.sliceOf(start * (1.0 + 1e-9)), k);
        EXPECT_EQ(grid.sliceOf(end * (1.0 - 1e-9)), k);
        EXPECT_EQ(grid.sliceOf(std::sqrt(start * end)), k);
        // The shader's formula: floor(log(depth) * scale + bias).
        EXPECT_EQ(int(std::floor(std::log(std::sqrt(start * end)) * grid.sliceScale() + grid.sliceBias())), k);
    }
    EXPECT_EQ(grid.sliceOf(0.01), 0) << "before near: clamped";
    EXPECT_EQ(grid.sliceOf(1e6), 23) << "beyond far: clamped";
    EXPECT_EQ(grid.sliceOf(-1.0), 0);
}

TEST(LightBinning, ListsAreAscendingAndSkipUnboundedLights) {
    const TileGrid grid{64, 32, 16};
    const glm::dmat4 projection = perspective(60.0, 2.0, 0.1, 100.0);
    Light point;
    point.position = {0, 0, -5};
    point.range = 1.0;
    Light sun;
    sun.type = LightType::Directional;
    Light dark = point;
    dark.intensity = glm::dvec3(0.0);
    std::vector<LightBounds> bounds;
    for (const Light& l : {point, sun, dark, point})
        bounds.push_back(lightBounds(l, 1e-3));
    const std::vector<DepthRange> depths(grid.tileCount(), DepthRange{1.0, 10.0});
    const auto bins = binLightsToTiles(bounds, projection, grid, depths);
    ASSERT_TRUE(bins.has_value());
    std::size_t listed = 0;
    for (std::size_t t = 0; t < bins->cellCount(); ++t) {
        const auto list = bins->list(t);
        if (list.empty()) continue;
        ++listed;
        ASSERT_EQ(list.size(), 2u);
        EXPECT_EQ(list[0], 0u);
        EXPECT_EQ(list[1], 3u);
    }
    EXPECT_GT(listed, 0u);
    // Behind the eye: in no tile.
    Light behind = point;
    behind.position = {0, 0, 5};
    const std::vector<LightBounds> back = {lightBounds(behind, 1e-3)};
    EXPECT_TRUE(binLightsToTiles(back, projection, grid, depths)->indices.empty());
}

TEST(LightBinning, RefusesTooManyPairsAndBadGrids) {
    const TileGrid grid{64, 64, 8};
    const glm::dmat4 projection = perspective(60.0, 1.0, 0.1, 100.0);
    Light everywhere;
    everywhere.position = {0, 0, -5};
    everywhere.attenuation = {1, 0, 0};  // no falloff, no range: reaches every tile
    const std::vector<LightBounds> bounds(4, lightBounds(everywhere, 1e-3));
    const std::vector<DepthRange> depths(grid.tileCount(), DepthRange{1.0, 10.0});
    const auto all = binLightsToTiles(bounds, projection, grid, depths);
    ASSERT_TRUE(all.has_value());
    EXPECT_EQ(all->indices.size(), 4 * grid.tileCount());
    const auto refused = binLightsToTiles(bounds, projection, grid, depths, BinningOptions{100});
    ASSERT_FALSE(refused.has_value());
    EXPECT_NE(refused.error().message.find("more than 100 light-cell pairs"), std::string::npos);
    EXPECT_FALSE(binLightsToTiles(bounds, projection, TileGrid{0, 64, 8}, {}).has_value());
    EXPECT_FALSE(binLightsToTiles(bounds, projection, grid, {}).has_value()) << "depths missing";
    EXPECT_FALSE(binLightsToClusters(bounds, projection, ClusterGrid{grid, 16, 1.0, kInf}).has_value())
        << "far must be the geometry's, finite";
    EXPECT_FALSE(binLightsToClusters(bounds, projection, ClusterGrid{grid, 0, 1.0, 10.0}).has_value());
}

}  // namespace
}  // namespace gbr
