#include "lighting/light_list.h"

#include "util/shading_constants.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gbr {

bool ViewFrustum::intersectsSphere(const glm::dvec3& centre, double radius) const {
    if (std::isinf(radius)) return true;
    for (const glm::dvec4& p : planes)
        if (glm::dot(glm::dvec3(p), centre) + p.w < -radius) return false;
    return true;
}

ViewFrustum frustumFromProjection(const glm::dmat4& projection) {
    // Gribb-Hartmann: clip-space -w <= x, y <= w and 0 <= z <= w (GL_ZERO_TO_ONE).
    const glm::dmat4 t = glm::transpose(projection);
    const glm::dvec4 rows[4] = {t[0], t[1], t[2], t[3]};
    const glm::dvec4 candidates[6] = {rows[3] + rows[0], rows[3] - rows[0], rows[3] + rows[1],
                                      rows[3] - rows[1], rows[2], rows[3] - rows[2]};
    ViewFrustum frustum;
    for (const glm::dvec4& c : candidates) {
        const double length = glm::length(glm::dvec3(c));
        // An infinite far plane has no normal: it culls nothing, so it is left out.
        if (length > 1e-300) frustum.planes.push_back(c / length);
    }
    return frustum;
}

static bool isZero(const glm::dvec3& v) { return v.r <= 0.0 && v.g <= 0.0 && v.b <= 0.0; }

LightList buildLightList(const std::vector<Light>& lights, const glm::dmat4& view,
                         const ViewFrustum& frustum, double cutoff, bool keep_zero_intensity,
                         const glm::dvec3& shading_origin) {
    LightList list;
    list.total = lights.size();
    std::array<std::vector<GpuLight>, kLightKindCount> by_type;
    std::array<std::vector<LightBounds>, kLightKindCount> bounds_by_type;
    std::array<std::vector<glm::vec4>, kLightKindCount> reach_by_type;
    std::array<std::vector<std::uint32_t>, kLightKindCount> source_by_type;
    const glm::dmat3 rotation(view);
    std::array<std::uint32_t, kLightKindCount> casting{};
    // The shadow-casting lights of each kind first, so that a kind's casting lights are one
    // range that the shaders' loops can give the shadow lookup alone (a loop bound, where a
    // per-light test would still run the lookup on llvmpipe's masked SIMD lanes).
    const auto casts = [&](std::size_t i) { return lights[i].shadow.casts && lightKind(lights[i].type).shadows; };
    std::vector<std::size_t> order(lights.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_partition(order.begin(), order.end(), casts);
    for (const std::size_t index : order) {
        const Light& light = lights[index];
        if (isZero(light.intensity) && !keep_zero_intensity) {
            ++list.dropped_zero;
            continue;
        }
        // Into shading space in double; the bounds are made there (the float rounding the
        // shader sees scales with distances from its origin), then moved to view space.
        Light shaded = light;
        shaded.position = glm::dvec3(view * glm::dvec4(light.position, 1.0)) - shading_origin;
        shaded.direction = glm::normalize(rotation * light.direction);
        const LightBounds shading_bounds = lightBounds(shaded, cutoff, -shading_origin);
        const LightBounds bounds = translatedBounds(shading_bounds, shading_origin);
        // A light below the cutoff everywhere adds exactly nothing; it is tested as a point,
        // so that keep_zero_intensity still keeps zero lights inside the view.
        const BoundingSphere sphere =
            bounds.reaches_nothing ? BoundingSphere{bounds.position, 0.0} : bounds.sphere;
        if (lightKind(light.type).positioned &&
            !frustum.intersectsSphere(sphere.centre, sphere.radius)) {
            ++list.dropped_outside;
            continue;
        }
        const glm::dvec3& position = shaded.position;
        const glm::dvec3& direction = shaded.direction;
        GpuLight g;
        g.position_range = glm::vec4(glm::vec3(position), float(light.range.value_or(0.0)));
        // The cone as 1 - cos, computed here in double: float(cos(cutoff)) is 1 below 0.014
        // degrees (SPEC 4.3). Intensities beyond float range saturate instead of becoming Inf.
        g.direction_one_minus_cos_cutoff =
            glm::vec4(glm::vec3(direction), float(oneMinusCosDegrees(light.cutoff_deg)));
        g.intensity_exponent =
            glm::vec4(saturatedVec3(light.intensity), saturatedFloat(light.exponent));
        g.attenuation_one_minus_cos_inner = glm::vec4(
            saturatedVec3(light.attenuation),
            float(light.inner_deg ? oneMinusCosDegrees(*light.inner_deg) : kUseExponent));
        g.extras = glm::vec4(kNoShadowMap, 0.0f, 0.0f, 0.0f);
        by_type[kindIndex(light.type)].push_back(g);
        bounds_by_type[kindIndex(light.type)].push_back(bounds);
        reach_by_type[kindIndex(light.type)].push_back(shaderReachSphere(shading_bounds));
        source_by_type[kindIndex(light.type)].push_back(std::uint32_t(index));
        if (casts(index)) ++casting[kindIndex(light.type)];
    }
    for (std::size_t t = 0; t < kLightKindCount; ++t) {
        list.casting_ends[t] = std::uint32_t(list.lights.size()) + casting[t];
        list.lights.insert(list.lights.end(), by_type[t].begin(), by_type[t].end());
        list.bounds.insert(list.bounds.end(), bounds_by_type[t].begin(), bounds_by_type[t].end());
        list.reach_spheres.insert(list.reach_spheres.end(), reach_by_type[t].begin(), reach_by_type[t].end());
        list.source.insert(list.source.end(), source_by_type[t].begin(), source_by_type[t].end());
        list.ends[t] = std::uint32_t(list.lights.size());
    }
    return list;
}

}  // namespace gbr
