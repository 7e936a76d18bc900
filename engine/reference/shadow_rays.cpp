#include "reference/shadow_rays.h"

#include "reference/hit_surface.h"

#include <cmath>
#include <limits>

namespace gbr::reference {

double shadowRayOffset(const glm::dvec3& p, const glm::dvec3& light_position) {
    return kShadowRayOffset * (1.0 + glm::length(p) + glm::length(light_position));
}

ShadowRay shadowRayTowards(const ShadingLight& light, LightType kind, const glm::dvec3& p) {
    ShadowRay out;
    out.ray.origin = p;
    if (!lightKind(kind).positioned) {
        out.ray.direction = -light.direction;  // unit already (prepareLight)
        out.t_min = shadowRayOffset(p, glm::dvec3(0.0));
        out.t_max = std::numeric_limits<double>::infinity();
        return out;
    }
    const glm::dvec3 to_light = light.position - p;
    const double d = glm::length(to_light);
    out.t_min = shadowRayOffset(p, light.position);
    out.t_max = d;
    // A light within the offset of p has nothing between them (t_max <= t_min: no hit counts);
    // the direction is then any unit vector, never 0 / 0.
    out.ray.direction = d > 0.0 ? to_light / d : glm::dvec3(0.0, 1.0, 0.0);
    return out;
}

double ShadowRays::visibility(const ShadingLight& light, LightType kind, const glm::dvec3& p) const {
    const ShadowRay r = shadowRayTowards(light, kind, p);
    if (!(r.t_min < r.t_max)) return 1.0;
    // anyHit's range is closed; the bounds themselves do not count (t <= t_min is the offset,
    // t = t_max the light itself).
    const double t_min = std::nextafter(r.t_min, std::numeric_limits<double>::infinity());
    const double t_max = std::nextafter(r.t_max, 0.0);
    const bool occluded = geometry_.bvh.anyHit(r.ray, t_min, t_max, [&](const BvhHit& hit) {
        return hit.primitive != own_primitive_ && blocksLight(geometry_, hit);
    });
    return occluded ? 0.0 : 1.0;
}

}  // namespace gbr::reference
