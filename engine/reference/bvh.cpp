#include "reference/bvh.h"

#include <algorithm>
#include <numeric>

namespace gbr::reference {

std::optional<BvhHit> intersectTriangle(const Ray& ray, const BvhTriangle& tri, double t_min,
                                        double t_max) {
    const glm::dvec3 e1 = tri.v1 - tri.v0;
    const glm::dvec3 e2 = tri.v2 - tri.v0;
    const glm::dvec3 p = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
    const double inv_det = 1.0 / det;
    const glm::dvec3 s = ray.origin - tri.v0;
    const double u = glm::dot(s, p) * inv_det;
    // Written as !(in range) so NaN is rejected too.
    if (!(u >= 0.0 && u <= 1.0)) return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(ray.direction, q) * inv_det;
    if (!(v >= 0.0 && u + v <= 1.0)) return std::nullopt;
    const double t = glm::dot(e2, q) * inv_det;
    if (!(t >= t_min && t <= t_max)) return std::nullopt;
    return BvhHit{t, u, v, 0};
}

namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kMaxLeafSize = 4;
// SAH costs relative to one triangle test.
constexpr double kTraversalCost = 1.0;
constexpr double kIntersectionCost = 1.0;

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
    void grow(const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return lo.x > hi.x; }
    double halfArea() const {
        if (empty()) return 0.0;
        const glm::dvec3 e = hi - lo;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

bool usable(const BvhTriangle& t) {
    const glm::dvec3 n = glm::cross(t.v1 - t.v0, t.v2 - t.v0);
    const double n2 = glm::dot(n, n);
    // A non-finite vertex makes n2 NaN or inf (or, with inf - inf, NaN), never a finite > 0.
    auto finite = [](const glm::dvec3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    return std::isfinite(n2) && n2 > 0.0 && finite(t.v0) && finite(t.v1) && finite(t.v2);
}

// What build() works on: per-primitive bounds and centroid, permuted in place.
struct Prim {
    Box box;
    glm::dvec3 centroid{0.0};
    std::uint32_t index = 0;  // into the input triangles
};

struct Split {
    int axis = -1;
    double position = 0.0;  // centroids < position go left
    double cost = std::numeric_limits<double>::infinity();
};

// Bins the centroids along all three axes in one pass over the primitives (they do not fit
// in cache for large meshes, so one pass instead of three is what makes the build fast), then
// costs every plane between bins with the surface area heuristic.
Split findSahSplit(const Prim* prims, std::uint32_t count, const Box& centroids) {
    std::array<std::array<Box, kBins>, 3> boxes;
    std::array<std::array<std::uint32_t, kBins>, 3> counts{};
    glm::dvec3 scale(0.0);
    for (int axis = 0; axis < 3; ++axis) {
        const double extent = centroids.hi[axis] - centroids.lo[axis];
        scale[axis] = extent > 0.0 ? kBins / extent : 0.0;
    }
    for (std::uint32_t k = 0; k < count; ++k) {
        const Prim& p = prims[k];
        for (int axis = 0; axis < 3; ++axis) {
            const int b = std::min(kBins - 1,
                                   int((p.centroid[axis] - centroids.lo[axis]) * scale[axis]));
            boxes[axis][b].grow(p.box);
            ++counts[axis][b];
        }
    }
    Split best;
    for (int axis = 0; axis < 3; ++axis) {
        if (scale[axis] == 0.0) continue;
        // Sweep from the right, then from the left, to cost every plane between bins.
        std::array<double, kBins> right_area{};
        std::array<std::uint32_t, kBins> right_count{};
        Box acc;
        std::uint32_t n = 0;
        for (int b = kBins - 1; b > 0; --b) {
            acc.grow(boxes[axis][b]);
            n += counts[axis][b];
            right_area[b] = acc.halfArea();
            right_count[b] = n;
        }
        acc = Box{};
        n = 0;
        for (int b = 0; b < kBins - 1; ++b) {
            acc.grow(boxes[axis][b]);
            n += counts[axis][b];
            if (n == 0 || right_count[b + 1] == 0) continue;
            const double cost = acc.halfArea() * n + right_area[b + 1] * right_count[b + 1];
            if (cost < best.cost) {
                best.axis = axis;
                best.position = centroids.lo[axis] + (b + 1) / scale[axis];
                best.cost = cost;
            }
        }
    }
    return best;
}

}  // namespace

Bvh Bvh::build(std::vector<BvhTriangle> input) {
    std::erase_if(input, [](const BvhTriangle& t) { return !usable(t); });
    Bvh bvh;
    if (input.empty()) return bvh;

    std::vector<Prim> prims(input.size());
    for (std::size_t k = 0; k < input.size(); ++k) {
        Prim& p = prims[k];
        p.box.grow(input[k].v0);
        p.box.grow(input[k].v1);
        p.box.grow(input[k].v2);
        p.centroid = (p.box.lo + p.box.hi) * 0.5;
        p.index = std::uint32_t(k);
    }

    // A binary tree over n leaves of >= 1 triangle has at most 2n - 1 nodes; reserving keeps
    // the array from reallocating while building.
    bvh.nodes_.reserve(2 * prims.size());
    bvh.nodes_.emplace_back();
    struct Task {
        std::uint32_t node;
        std::uint32_t begin;
        std::uint32_t end;
        int depth;
    };
    std::vector<Task> tasks{{0, 0, std::uint32_t(prims.size()), 1}};
    while (!tasks.empty()) {
        const Task task = tasks.back();
        tasks.pop_back();
        bvh.depth_ = std::max(bvh.depth_, task.depth);
        Box bounds, centroids;
        for (std::uint32_t k = task.begin; k < task.end; ++k) {
            bounds.grow(prims[k].box);
            centroids.grow(prims[k].centroid);
        }
        Node& node = bvh.nodes_[task.node];
        node.lo = bounds.lo;
        node.hi = bounds.hi;
        const std::uint32_t count = task.end - task.begin;
        auto makeLeaf = [&] {
            node.first = task.begin;
            node.count = count;
        };
        if (count <= 1) {
            makeLeaf();
            continue;
        }

        std::uint32_t mid = task.begin;
        Split split;
        if (task.depth < kMedianDepth) split = findSahSplit(&prims[task.begin], count, centroids);
        if (split.axis >= 0) {
            const double leaf_cost = kIntersectionCost * count * bounds.halfArea();
            const double split_cost = kTraversalCost * bounds.halfArea() +
                                      kIntersectionCost * split.cost;
            if (count <= kMaxLeafSize && leaf_cost <= split_cost) {
                makeLeaf();
                continue;
            }
            mid = std::uint32_t(std::partition(prims.begin() + task.begin,
                                               prims.begin() + task.end,
                                               [&](const Prim& p) {
                                                   return p.centroid[split.axis] <
                                                          split.position;
                                               }) -
                                prims.begin());
        }
        if (mid == task.begin || mid == task.end) {
            // No usable plane (all centroids equal, or too deep): split at the median of the
            // longest centroid axis, which always makes progress and keeps the depth bounded.
            if (count <= kMaxLeafSize) {
                makeLeaf();
                continue;
            }
            const glm::dvec3 e = centroids.hi - centroids.lo;
            const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
            mid = task.begin + count / 2;
            std::nth_element(prims.begin() + task.begin, prims.begin() + mid,
                             prims.begin() + task.end, [axis](const Prim& a, const Prim& b) {
                                 return a.centroid[axis] < b.centroid[axis];
                             });
        }
        const auto left = std::uint32_t(bvh.nodes_.size());
        node.first = left;
        node.count = 0;
        bvh.nodes_.emplace_back();  // `node` may dangle from here on; it is not used again
        bvh.nodes_.emplace_back();
        tasks.push_back({left, task.begin, mid, task.depth + 1});
        tasks.push_back({left + 1, mid, task.end, task.depth + 1});
    }

    bvh.triangles_.reserve(prims.size());
    for (const Prim& p : prims) bvh.triangles_.push_back(input[p.index]);
    return bvh;
}

}  // namespace gbr::reference
