// The reference renderer's BVH against brute force: every query must give exactly what testing
// every triangle gives, since the reference is the yardstick for everything else.
#include "reference/bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

using namespace gbr::reference;

namespace {

std::vector<BvhTriangle> randomTriangles(std::size_t count, double spread, double size,
                                         unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> pos(-spread, spread);
    std::uniform_real_distribution<double> off(-size, size);
    std::vector<BvhTriangle> out;
    for (std::size_t k = 0; k < count; ++k) {
        const glm::dvec3 c(pos(rng), pos(rng), pos(rng));
        out.push_back({c + glm::dvec3(off(rng), off(rng), off(rng)),
                       c + glm::dvec3(off(rng), off(rng), off(rng)),
                       c + glm::dvec3(off(rng), off(rng), off(rng)), std::uint32_t(k % 7),
                       std::uint32_t(k)});
    }
    return out;
}

Ray randomRay(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> pos(-12.0, 12.0);
    std::normal_distribution<double> dir(0.0, 1.0);
    glm::dvec3 d(dir(rng), dir(rng), dir(rng));
    return Ray{glm::dvec3(pos(rng), pos(rng), pos(rng)), glm::normalize(d)};
}

// The nearest accepted hit by testing every triangle, identified by the triangle field.
std::optional<std::pair<double, std::uint32_t>> bruteNearest(
    const std::vector<BvhTriangle>& tris, const Ray& ray, double t_min, double t_max,
    bool (*accept)(const BvhTriangle&)) {
    std::optional<std::pair<double, std::uint32_t>> best;
    for (const BvhTriangle& t : tris) {
        auto hit = intersectTriangle(ray, t, t_min, t_max);
        if (!hit || !accept(t)) continue;
        if (!best || hit->t < best->first) best = {hit->t, t.triangle};
    }
    return best;
}

bool acceptAll(const BvhTriangle&) { return true; }
bool acceptEven(const BvhTriangle& t) { return t.triangle % 2 == 0; }

void expectSameAsBrute(const Bvh& bvh, const std::vector<BvhTriangle>& tris,
                       bool (*accept)(const BvhTriangle&), unsigned seed, int rays) {
    std::mt19937_64 rng(seed);
    int hits = 0;
    for (int r = 0; r < rays; ++r) {
        const Ray ray = randomRay(rng);
        const double t_min = r % 3 == 0 ? 2.0 : 0.0;
        const auto expected = bruteNearest(tris, ray, t_min, 1e30, accept);
        const auto got = bvh.nearestHit(ray, t_min, 1e30, [&](const BvhHit& h) {
            return accept(bvh.triangles()[h.primitive]);
        });
        ASSERT_EQ(expected.has_value(), got.has_value()) << "ray " << r;
        if (!got) continue;
        ++hits;
        // Same t exactly: the BVH runs the same intersection routine on the same triangle.
        EXPECT_EQ(expected->first, got->t) << "ray " << r;
        EXPECT_EQ(expected->second, bvh.triangles()[got->primitive].triangle) << "ray " << r;
    }
    EXPECT_GT(hits, rays / 10) << "too few hits for the test to mean anything";
}

}  // namespace

TEST(Bvh, TriangleIntersectionBarycentrics) {
    const BvhTriangle tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 0};
    const auto hit = intersectTriangle(Ray{{0.25, 0.5, 2.0}, {0, 0, -1}}, tri, 0.0, 10.0);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->t, 2.0);
    EXPECT_DOUBLE_EQ(hit->u, 0.25);
    EXPECT_DOUBLE_EQ(hit->v, 0.5);
    // Both faces are hit: culling is the caller's business.
    EXPECT_TRUE(intersectTriangle(Ray{{0.25, 0.5, -2.0}, {0, 0, 1}}, tri, 0.0, 10.0));
    // Outside, behind, beyond t_max, in the plane.
    EXPECT_FALSE(intersectTriangle(Ray{{0.75, 0.5, 2.0}, {0, 0, -1}}, tri, 0.0, 10.0));
    EXPECT_FALSE(intersectTriangle(Ray{{0.25, 0.5, 2.0}, {0, 0, 1}}, tri, 0.0, 10.0));
    EXPECT_FALSE(intersectTriangle(Ray{{0.25, 0.5, 2.0}, {0, 0, -1}}, tri, 0.0, 1.5));
    EXPECT_FALSE(intersectTriangle(Ray{{-1, 0.5, 0}, {1, 0, 0}}, tri, 0.0, 10.0));
}

TEST(Bvh, SharedEdgeIsNeverACrack) {
    // Two triangles of a quad; rays exactly along the shared diagonal hit at least one.
    const std::vector<BvhTriangle> quad{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, 0, 0},
                                        {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}, 0, 1}};
    const Bvh bvh = Bvh::build(quad);
    for (int k = 0; k <= 64; ++k) {
        const double s = k / 64.0;
        const auto hit = bvh.nearestHit(Ray{{s, s, 1.0}, {0, 0, -1}}, 0.0, 10.0,
                                        [](const BvhHit&) { return true; });
        EXPECT_TRUE(hit) << "diagonal point " << s;
    }
}

TEST(Bvh, NearestHitEqualsBruteForce) {
    const auto tris = randomTriangles(3000, 10.0, 0.8, 1);
    const Bvh bvh = Bvh::build(tris);
    EXPECT_EQ(bvh.triangles().size(), tris.size());
    expectSameAsBrute(bvh, tris, acceptAll, 2, 3000);
}

TEST(Bvh, FilterRejectsAndTraversalGoesOn) {
    const auto tris = randomTriangles(3000, 10.0, 0.8, 3);
    const Bvh bvh = Bvh::build(tris);
    expectSameAsBrute(bvh, tris, acceptEven, 4, 3000);
}

TEST(Bvh, LargeAndTinyTrianglesMixed) {
    // Long slivers across the whole scene stress the SAH split and the box test.
    auto tris = randomTriangles(2000, 10.0, 0.05, 5);
    auto big = randomTriangles(50, 1.0, 15.0, 6);
    for (auto& t : big) t.triangle += 100000;
    tris.insert(tris.end(), big.begin(), big.end());
    const Bvh bvh = Bvh::build(tris);
    expectSameAsBrute(bvh, tris, acceptAll, 7, 3000);
}

TEST(Bvh, AxisAlignedFlatGeometry) {
    // A grid of quads in the plane y = 0: every box is flat in y, and rays along the axes
    // give zero direction components (the slab test's 0 * inf case).
    std::vector<BvhTriangle> tris;
    std::uint32_t id = 0;
    for (int x = -20; x < 20; ++x)
        for (int z = -20; z < 20; ++z) {
            const glm::dvec3 a(x, 0, z), b(x + 1, 0, z), c(x + 1, 0, z + 1), d(x, 0, z + 1);
            tris.push_back({a, c, b, 0, id++});
            tris.push_back({a, d, c, 0, id++});
        }
    const Bvh bvh = Bvh::build(tris);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> pos(-19.9, 19.9);
    for (int r = 0; r < 2000; ++r) {
        const Ray ray{{pos(rng), 3.0, pos(rng)}, {0, -1, 0}};
        const auto hit = bvh.nearestHit(ray, 0.0, 1e30, [](const BvhHit&) { return true; });
        ASSERT_TRUE(hit) << "ray " << r;
        EXPECT_DOUBLE_EQ(hit->t, 3.0);
    }
    // Integer coordinates put rays exactly on grid lines and corners.
    for (int x = -19; x < 20; ++x) {
        const auto hit = bvh.nearestHit(Ray{{double(x), 1.0, double(x)}, {0, -1, 0}}, 0.0, 1e30,
                                        [](const BvhHit&) { return true; });
        EXPECT_TRUE(hit) << "corner " << x;
    }
    // A ray in the plane itself hits nothing (det == 0), and does not crash or loop.
    EXPECT_FALSE(bvh.nearestHit(Ray{{-30, 0, 0.5}, {1, 0, 0}}, 0.0, 1e30,
                                [](const BvhHit&) { return true; }));
}

TEST(Bvh, ForEachHitFindsEveryHit) {
    const auto tris = randomTriangles(2000, 5.0, 1.0, 9);
    const Bvh bvh = Bvh::build(tris);
    std::mt19937_64 rng(10);
    for (int r = 0; r < 500; ++r) {
        const Ray ray = randomRay(rng);
        std::vector<std::uint32_t> expected, got;
        for (const BvhTriangle& t : tris)
            if (intersectTriangle(ray, t, 0.5, 20.0)) expected.push_back(t.triangle);
        bvh.forEachHit(ray, 0.5, 20.0, [&](const BvhHit& h) {
            got.push_back(bvh.triangles()[h.primitive].triangle);
        });
        std::sort(expected.begin(), expected.end());
        std::sort(got.begin(), got.end());
        ASSERT_EQ(expected, got) << "ray " << r;
    }
}

TEST(Bvh, DegenerateInputs) {
    EXPECT_FALSE(Bvh().nearestHit(Ray{}, 0.0, 1.0, [](const BvhHit&) { return true; }));
    EXPECT_EQ(Bvh::build({}).nodeCount(), 0u);
    // Zero-area and non-finite triangles are dropped.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const Bvh dropped = Bvh::build({{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, 0, 0},
                                    {{nan, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 1},
                                    {{inf, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 2},
                                    {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 3}});
    ASSERT_EQ(dropped.triangles().size(), 1u);
    EXPECT_EQ(dropped.triangles()[0].triangle, 3u);
    // Thousands of identical triangles (no SAH plane exists) still build and are found.
    std::vector<BvhTriangle> same(5000, BvhTriangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 0});
    for (std::uint32_t k = 0; k < same.size(); ++k) same[k].triangle = k;
    const Bvh stacked = Bvh::build(same);
    EXPECT_LE(stacked.depth(), Bvh::kStackSize - 1);
    std::size_t count = 0;
    stacked.forEachHit(Ray{{0.2, 0.2, 1}, {0, 0, -1}}, 0.0, 10.0,
                       [&](const BvhHit&) { ++count; });
    EXPECT_EQ(count, same.size());
}

TEST(Bvh, HundredThousandTrianglesBuild) {
    const auto tris = randomTriangles(100000, 50.0, 0.5, 11);
    const auto start = std::chrono::steady_clock::now();
    const Bvh bvh = Bvh::build(tris);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    // Printed, not asserted: timing depends on the machine and its load.
    std::printf("BVH build: %zu triangles, %zu nodes, depth %d, %.1f ms\n",
                bvh.triangles().size(), bvh.nodeCount(), bvh.depth(), ms);
    EXPECT_EQ(bvh.triangles().size(), tris.size());
    EXPECT_LE(bvh.depth(), Bvh::kStackSize - 1);
    expectSameAsBrute(bvh, tris, acceptAll, 12, 200);
}
