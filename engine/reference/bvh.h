// A bounding volume hierarchy over world-space triangles, in double, for the reference
// renderer's primary rays. Built once with binned SAH into one flat node array; queried by
// many threads at once (every query is const and allocation-free).
#pragma once

#include "reference/camera_rays.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace gbr::reference {

// One triangle in world space and where it came from: Scene::instances[instance], triangle
// `triangle` of that instance's mesh (indices[3 * triangle ...]).
struct BvhTriangle {
    glm::dvec3 v0{0.0};
    glm::dvec3 v1{0.0};
    glm::dvec3 v2{0.0};
    std::uint32_t instance = 0;
    std::uint32_t triangle = 0;
};

// A ray/triangle intersection: ray parameter t, barycentrics (u on v1, v on v2, so the point
// is (1-u-v) v0 + u v1 + v v2) and the index into Bvh::triangles().
struct BvhHit {
    double t = 0.0;
    double u = 0.0;
    double v = 0.0;
    std::uint32_t primitive = 0;
};

// Möller–Trumbore in double with inclusive edge tests, so a ray through a shared edge hits at
// least one of the two triangles (a ray exactly on it may hit both). Only det == 0 (the ray in
// the triangle's plane, or a zero-area triangle) is rejected; the sign of det is left to the
// caller's filter, which knows whether the material is single-sided.
std::optional<BvhHit> intersectTriangle(const Ray& ray, const BvhTriangle& triangle,
                                        double t_min, double t_max);

// Coplanar surfaces meet a ray at one distance up to rounding (a box resting on a floor, a
// decal in a wall): which one rounds nearer is noise, pixel by pixel. Two hits within
// tieWindow of each other are therefore one distance, and a fixed rule picks between them
// (docs/accuracy.md, "Coplanar hits"): the window is far above the double rounding of the
// intersection (~1e-15 t) and far below what a 32-bit float depth buffer resolves
// (~1.2e-7 t), so only surfaces that no renderer can order are tied, and GL and the
// reference order all others alike.
inline constexpr double kTieRelative = 1e-9;
inline double tieWindow(double t) { return kTieRelative * std::max(1.0, std::abs(t)); }
inline bool sameDistance(double a, double b) {
    return std::abs(a - b) <= tieWindow(std::max(std::abs(a), std::abs(b)));
}

// Among tied hits the one drawn first wins, as a depth test that fails on equal depth
// resolves an exact tie: the lower instance (scene order), then the lower triangle.
inline bool precedes(const BvhHit& a, const BvhTriangle& ta, const BvhHit& b, const BvhTriangle& tb) {
    if (!sameDistance(a.t, b.t)) return a.t < b.t;
    return ta.instance != tb.instance ? ta.instance < tb.instance : ta.triangle < tb.triangle;
}

class Bvh {
public:
    Bvh() = default;
    // Triangles with a non-finite vertex or zero area can never be hit and are dropped.
    static Bvh build(std::vector<BvhTriangle> triangles);

    // The nearest hit with t in [t_min, t_max] that `accept(const BvhHit&) -> bool` keeps,
    // hits within tieWindow of each other ordered by `precedes` (so the result does not depend
    // on rounding or on the traversal order). The filter rejects what the ray passes through
    // (back faces of single-sided materials, alpha-masked texels, transparent surfaces when
    // looking for the opaque one).
    template <class Accept>
    std::optional<BvhHit> nearestHit(const Ray& ray, double t_min, double t_max,
                                     Accept&& accept) const;

    // Calls `visit(const BvhHit&)` for every hit with t in [t_min, t_max], in no order.
    template <class Visit>
    void forEachHit(const Ray& ray, double t_min, double t_max, Visit&& visit) const;

    // Whether some hit with t in [t_min, t_max] passes `accept(const BvhHit&) -> bool`; stops at
    // the first one found (shadow rays: any occluder will do).
    template <class Accept>
    bool anyHit(const Ray& ray, double t_min, double t_max, Accept&& accept) const;

    // In leaf order; BvhHit::primitive indexes this.
    const std::vector<BvhTriangle>& triangles() const { return triangles_; }
    std::size_t nodeCount() const { return nodes_.size(); }
    int depth() const { return depth_; }

    // Deep enough for any tree build() makes: past kMedianDepth it only splits at the median.
    static constexpr int kMedianDepth = 64;
    static constexpr int kStackSize = 128;

private:
    // An inner node has count == 0 and its children at first and first + 1; a leaf holds
    // triangles_[first, first + count).
    struct Node {
        glm::dvec3 lo{0.0};
        glm::dvec3 hi{0.0};
        std::uint32_t first = 0;
        std::uint32_t count = 0;
    };
    struct RayBox {  // per-ray constants of the slab test
        glm::dvec3 origin{0.0};
        glm::dvec3 inv_dir{0.0};
        glm::bvec3 parallel{false};  // direction component (near) zero
    };
    static RayBox prepare(const Ray& ray);
    // Entry distance into the node's box within [t_min, t_max], or +inf when missed.
    static double enter(const Node& node, const RayBox& rb, double t_min, double t_max);

    std::vector<Node> nodes_;
    std::vector<BvhTriangle> triangles_;
    int depth_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Queries are templates so the filter inlines; the traversal is nearest-child first.

inline Bvh::RayBox Bvh::prepare(const Ray& ray) {
    RayBox rb;
    rb.origin = ray.origin;
    for (int a = 0; a < 3; ++a) {
        // A (near-)zero component would give 0 * inf = NaN for an origin on a slab face; such
        // an axis is tested by containment instead. Below 1e-150 the ray moves less than
        // 1e-150 t along the axis, which no scene can resolve.
        rb.parallel[a] = std::abs(ray.direction[a]) < 1e-150;
        rb.inv_dir[a] = rb.parallel[a] ? 0.0 : 1.0 / ray.direction[a];
    }
    return rb;
}

inline double Bvh::enter(const Node& node, const RayBox& rb, double t_min, double t_max) {
    constexpr double kMiss = std::numeric_limits<double>::infinity();
    double t_enter = t_min;
    double t_exit = kMiss;
    for (int a = 0; a < 3; ++a) {
        if (rb.parallel[a]) {
            if (rb.origin[a] < node.lo[a] || rb.origin[a] > node.hi[a]) return kMiss;
            continue;
        }
        double t0 = (node.lo[a] - rb.origin[a]) * rb.inv_dir[a];
        double t1 = (node.hi[a] - rb.origin[a]) * rb.inv_dir[a];
        if (t0 > t1) std::swap(t0, t1);
        t_enter = std::max(t_enter, t0);
        t_exit = std::min(t_exit, t1);
    }
    // Widen the exit by the rounding bound of the slab arithmetic (pbrt's 1 + 2 gamma(3)) so a
    // triangle lying on a box face (a flat box) is never missed.
    t_exit += std::abs(t_exit) * (6.0 * std::numeric_limits<double>::epsilon());
    t_exit = std::min(t_max, t_exit);
    return t_enter <= t_exit ? t_enter : kMiss;
}

template <class Accept>
std::optional<BvhHit> Bvh::nearestHit(const Ray& ray, double t_min, double t_max,
                                      Accept&& accept) const {
    std::optional<BvhHit> best;
    if (nodes_.empty() || !(t_min <= t_max)) return best;
    const double t_limit = t_max;
    const RayBox rb = prepare(ray);
    constexpr double kMiss = std::numeric_limits<double>::infinity();
    // Each pending node keeps its entry distance, so nodes behind a hit found meanwhile are
    // skipped when popped.
    std::array<std::uint32_t, kStackSize> stack;
    std::array<double, kStackSize> stack_enter;
    int top = 0;
    const double root_enter = enter(nodes_[0], rb, t_min, t_max);
    if (root_enter == kMiss) return best;
    stack[top] = 0;
    stack_enter[top++] = root_enter;
    while (top > 0) {
        --top;
        if (stack_enter[top] > t_max) continue;
        const Node& node = nodes_[stack[top]];
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
                auto hit = intersectTriangle(ray, triangles_[k], t_min, t_max);
                if (!hit) continue;
                hit->primitive = k;
                if (best && !precedes(*hit, triangles_[k], *best, triangles_[best->primitive])) continue;
                if (!accept(*hit)) continue;
                best = hit;
                // Farther hits can no longer win, tied ones still can.
                t_max = std::min(t_limit, hit->t + tieWindow(hit->t));
            }
            continue;
        }
        const double ta = enter(nodes_[node.first], rb, t_min, t_max);
        const double tb = enter(nodes_[node.first + 1], rb, t_min, t_max);
        // Push the farther child first so the nearer one is visited first and shrinks t_max.
        const bool a_first = ta <= tb;
        const std::uint32_t near_child = a_first ? node.first : node.first + 1;
        const std::uint32_t far_child = a_first ? node.first + 1 : node.first;
        const double near_enter = a_first ? ta : tb;
        const double far_enter = a_first ? tb : ta;
        if (far_enter != kMiss) {
            stack[top] = far_child;
            stack_enter[top++] = far_enter;
        }
        if (near_enter != kMiss) {
            stack[top] = near_child;
            stack_enter[top++] = near_enter;
        }
    }
    return best;
}

template <class Visit>
void Bvh::forEachHit(const Ray& ray, double t_min, double t_max, Visit&& visit) const {
    anyHit(ray, t_min, t_max, [&visit](const BvhHit& hit) {
        visit(hit);
        return false;  // never stop: every hit is visited
    });
}

template <class Accept>
bool Bvh::anyHit(const Ray& ray, double t_min, double t_max, Accept&& accept) const {
    if (nodes_.empty() || !(t_min <= t_max)) return false;
    const RayBox rb = prepare(ray);
    constexpr double kMiss = std::numeric_limits<double>::infinity();
    std::array<std::uint32_t, kStackSize> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Node& node = nodes_[index];
        if (enter(node, rb, t_min, t_max) == kMiss) continue;
        if (node.count > 0) {
            for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
                auto hit = intersectTriangle(ray, triangles_[k], t_min, t_max);
                if (!hit) continue;
                hit->primitive = k;
                if (accept(*hit)) return true;
            }
            continue;
        }
        stack[top++] = node.first + 1;
        stack[top++] = node.first;
    }
    return false;
}

}  // namespace gbr::reference
