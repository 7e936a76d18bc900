// How long the CPU light lists take to build on the benchmark scene, and how efficient they
// are per pixel (oracle pairs / evaluated pairs, as `gbr bench` defines them). Not a test:
// disabled, no timed assertion. Run it by hand:
//   build/ci/tests/test_light_binning_benchmark --gtest_also_run_disabled_tests
// docs/light-culling.md quotes its output. The pixels' view-space points come from the CPU
// reference's BVH (primary rays of the same camera), standing in for the G-buffer.
#include "lighting/light_binning.h"
#include "lighting/light_list.h"
#include "reference/camera_rays.h"
#include "reference/scene_geometry.h"
#include "scene/light_generator.h"
#include "scene/scene_loader.h"
#include "unit/test_view_matrices.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <functional>
#include <thread>

namespace gbr {
namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr double kEps = 1e-3;

double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// Median milliseconds of `runs` calls: this thread's CPU time (for one-thread work: this
// machine is shared, and CPU time does not count the time other processes hold the core), or
// wall time (for work on several threads).
double medianMs(int runs, bool cpu_time, const std::function<void()>& work) {
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = threadCpuMs();
        work();
        ms.push_back(cpu_time ? threadCpuMs() - cpu_start
                              : std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

// SPEC 9's oracle for one pixel and light: the incident intensity reaches the cutoff (the
// shader's own test, in double on its float inputs), inside the range and the cone.
bool oracle(const GpuLight& g, bool spot, const glm::dvec3& p) {
    const glm::dvec3 from = p - glm::dvec3(g.position_range);
    const double d = glm::length(from);
    const glm::dvec3 abc(g.attenuation_one_minus_cos_inner);
    const double peak = std::max({g.intensity_exponent.r, g.intensity_exponent.g, g.intensity_exponent.b});
    if (peak / std::max(abc.x + abc.y * d + abc.z * d * d, 1e-8) < kEps) return false;
    if (g.position_range.w > 0.0f && d >= g.position_range.w) return false;
    return !spot || d == 0.0 ||
           1.0 - glm::dot(from / d, glm::dvec3(g.direction_one_minus_cos_cutoff)) <= g.direction_one_minus_cos_cutoff.w;
}

struct Pixels {
    std::vector<glm::dvec3> view_points;  // window order: row 0 at the bottom
    std::vector<bool> covered;
    std::vector<DepthRange> tile_depths;
    DepthRange visible;
};

Pixels castPixels(const Scene& scene, const glm::dmat4& view, const TileGrid& grid) {
    auto rays = reference::CameraRays::make(scene.camera, kWidth, kHeight);
    auto geometry = reference::buildSceneGeometry(scene);
    EXPECT_TRUE(rays && geometry);
    Pixels px;
    px.view_points.resize(std::size_t(kWidth) * kHeight);
    px.covered.assign(px.view_points.size(), false);
    std::vector<char> covered(px.view_points.size(), 0);
    const auto rows = [&](int first, int step) {
        for (int j = first; j < kHeight; j += step)
            for (int i = 0; i < kWidth; ++i) {
                const reference::Ray ray = rays->ray(i, j);
                const auto hit = geometry->bvh.nearestHit(ray, rays->tMin(ray), rays->tMax(ray),
                                                          [](const reference::BvhHit&) { return true; });
                if (!hit) continue;
                const std::size_t k = std::size_t(kHeight - 1 - j) * kWidth + i;
                px.view_points[k] = glm::dvec3(view * glm::dvec4(ray.origin + ray.direction * hit->t, 1.0));
                covered[k] = 1;
            }
    };
    std::thread other(rows, 1, 2);
    rows(0, 2);
    other.join();
    px.tile_depths.resize(grid.tileCount());
    for (std::size_t k = 0; k < covered.size(); ++k) {
        if (!covered[k]) continue;
        px.covered[k] = true;
        const int x = int(k % kWidth), y = int(k / kWidth);
        const double depth = -px.view_points[k].z;
        px.tile_depths[std::size_t(y / grid.tile_size) * grid.tilesX() + std::size_t(x / grid.tile_size)].include(depth);
        px.visible.include(depth);
    }
    return px;
}

struct Efficiency {
    double evaluated = 0, oracle = 0;
};

// Sums, over covered pixels, the list length of the pixel's cell and the lights of it that
// pass the oracle; every 101st pixel also checks that no light outside the list passes.
Efficiency measure(const LightList& list, const LightBins& bins, const Pixels& px,
                   const std::function<std::size_t(int, int, double)>& cell_of) {
    Efficiency e;
    for (std::size_t k = 0; k < px.view_points.size(); ++k) {
        if (!px.covered[k]) continue;
        const glm::dvec3& p = px.view_points[k];
        const auto cell = bins.list(cell_of(int(k % kWidth), int(k / kWidth), -p.z));
        e.evaluated += double(cell.size());
        for (std::uint32_t i : cell) e.oracle += oracle(list.lights[i], i >= list.begin(LightType::Spot), p);
        if (k % 101 != 0) continue;
        for (std::uint32_t i = list.unboundedEnd(); i < list.end(LightType::Spot); ++i) {
            if (oracle(list.lights[i], i >= list.begin(LightType::Spot), p)) {
                EXPECT_TRUE(std::binary_search(cell.begin(), cell.end(), i))
                    << "light " << i << " reaches pixel " << k << " but is not in its list";
            }
        }
    }
    return e;
}

TEST(LightBinningBenchmark, DISABLED_ManyLightsSceneAt1280x720) {
    auto loaded = loadScene(std::string(GBR_SOURCE_DIR) + "/scenes/many-lights.json", {});
    ASSERT_TRUE(loaded.has_value());
    Scene scene = std::move(*loaded);
    const Camera& camera = scene.camera;
    const glm::dmat4 view = test::viewMatrix(camera);
    const glm::dmat4 projection =
        test::perspective(camera.fov_y_deg, double(kWidth) / kHeight, camera.near, camera.far);
    const ViewFrustum frustum = frustumFromProjection(projection);
    for (int tile_size : {16, 8}) {
        const TileGrid tiles{kWidth, kHeight, tile_size};
        const Pixels px = castPixels(scene, view, tiles);
        std::size_t covered = 0;
        for (bool c : px.covered) covered += c;
        std::printf("%dx%d tiles; covered pixels %zu of %d, visible depth %.2f .. %.2f\n", tile_size,
                    tile_size, covered, kWidth * kHeight, px.visible.min, px.visible.max);
        std::printf("%6s %6s | %7s | %-20s | %-20s | %-20s | %-15s | %-15s\n", "lights", "kept",
                    "list ms", "tiled: cpu1, wall2", "clus16: cpu1, wall2", "clus24: cpu1, wall2",
                    "eff T C16 C24", "L/px T C16 orc");
        for (std::size_t count : {1024u, 4096u, 16384u, 65536u}) {
            ASSERT_TRUE(rescaleGenerators(scene, count).has_value());
            LightList list;
            const double list_ms = medianMs(5, true, [&] { list = buildLightList(scene.lights, view, frustum, kEps); });
            const ClusterGrid c16{tiles, 16, px.visible.min, px.visible.max};
            const ClusterGrid c24{tiles, 24, px.visible.min, px.visible.max};
            Result<LightBins> tiled, clustered16, clustered24;
            double ms[3][2];
            for (int threads : {1, 2}) {
                const BinningOptions options{std::size_t(1) << 26, threads};
                ms[0][threads - 1] = medianMs(5, threads == 1, [&] { tiled = binLightsToTiles(list.bounds, projection, tiles, px.tile_depths, options); });
                ms[1][threads - 1] = medianMs(5, threads == 1, [&] { clustered16 = binLightsToClusters(list.bounds, projection, c16, px.tile_depths, options); });
                ms[2][threads - 1] = medianMs(5, threads == 1, [&] { clustered24 = binLightsToClusters(list.bounds, projection, c24, px.tile_depths, options); });
            }
            ASSERT_TRUE(tiled && clustered16 && clustered24);
            const auto tile_of = [&](int x, int y, double) {
                return std::size_t(y / tile_size) * tiles.tilesX() + std::size_t(x / tile_size);
            };
            const auto cluster_of = [&](const ClusterGrid& g) {
                return [&, g](int x, int y, double depth) {
                    return std::size_t(g.sliceOf(depth)) * tiles.tileCount() + tile_of(x, y, depth);
                };
            };
            const Efficiency et = measure(list, *tiled, px, tile_of);
            const Efficiency e16 = measure(list, *clustered16, px, cluster_of(c16));
            const Efficiency e24 = measure(list, *clustered24, px, cluster_of(c24));
            std::printf("%6zu %6zu | %7.2f | %9.1f %9.1f | %9.1f %9.1f | %9.1f %9.1f | %4.2f %4.2f %4.2f | %4.0f %4.0f %4.1f\n",
                        count, list.lights.size(), list_ms, ms[0][0], ms[0][1], ms[1][0], ms[1][1],
                        ms[2][0], ms[2][1], et.oracle / et.evaluated, e16.oracle / e16.evaluated,
                        e24.oracle / e24.evaluated, et.evaluated / double(covered),
                        e16.evaluated / double(covered), e16.oracle / double(covered));
        }
    }
}

}  // namespace
}  // namespace gbr
