#include "lighting/cutoff_bound.h"

#include "lighting/light_bounds.h"

#include <algorithm>

namespace gbr {

namespace {

double largest(const glm::dvec3& c) { return std::max({c.r, c.g, c.b}); }

}  // namespace

CutoffBound cutoffBound(const Scene& scene, double eps) {
    CutoffBound bound{.eps = eps};
    if (!(eps > 0.0)) return bound;
    for (const Light& light : scene.lights) {
        if (!lightKind(light.type).positioned) continue;
        if (!(largest(light.intensity) > 0.0)) continue;
        // The cutoff limits a light whose reach under EPS is shorter than without it.
        if (lightReach(light, eps) < lightReach(light, 0.0)) ++bound.limited_lights;
    }
    for (const Material& m : scene.materials)
        bound.reflectance = std::max(bound.reflectance, m.k_diffuse * largest(m.color) +
                                                            m.k_specular * largest(m.specular_color));
    return bound;
}

}  // namespace gbr
