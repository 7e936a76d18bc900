// SPEC 4.5's exact visibility, which the reference computes and the GL shadow maps will be
// measured against: a double-precision ray from the shaded point p towards the light (along
// -l for a directional light) through the scene's BVH; V = 0 when an opaque or alpha-masked
// surface (hit_surface.h: blocksLight) lies on it before the light, else 1. Hits of the
// surface's own triangle and hits at t <= 1e-9 (1 + |p| + |p_L|) do not count: the ray starts
// on that triangle, and its rounding must not shadow it (docs/shadows.md).
#pragma once

#include "reference/bvh.h"
#include "reference/scene_geometry.h"
#include "reference/shading.h"

#include <cstdint>

namespace gbr::reference {

// SPEC 4.5's self-hit bound: hits at t <= kShadowRayOffset (1 + |p| + |p_L|) do not count
// (|p_L| = 0 for a directional light, which has no position).
inline constexpr double kShadowRayOffset = 1e-9;
double shadowRayOffset(const glm::dvec3& p, const glm::dvec3& light_position);

// The ray from p towards a light and how far it may go: to the light's position (t_max =
// |p_L - p|, the direction unit), or without end for a directional light (t_max = +inf).
struct ShadowRay {
    Ray ray;
    double t_min = 0.0;  // hits at t <= t_min do not count
    double t_max = 0.0;  // hits at t >= t_max lie at or beyond the light
};
ShadowRay shadowRayTowards(const ShadingLight& light, LightType kind, const glm::dvec3& p);

// V at a point on BVH primitive `own_primitive` (an index into Bvh::triangles()), the triangle
// the point lies on, whose hits do not count.
class ShadowRays final : public ShadowQuery {
public:
    ShadowRays(const SceneGeometry& geometry, std::uint32_t own_primitive)
        : geometry_(geometry), own_primitive_(own_primitive) {}
    double visibility(const ShadingLight& light, LightType kind, const glm::dvec3& p) const override;

private:
    const SceneGeometry& geometry_;
    std::uint32_t own_primitive_;
};

}  // namespace gbr::reference
