#include "lighting/light_list.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gbr {

double lightReach(const Light& light, double eps) {
    const double inf = std::numeric_limits<double>::infinity();
    if (light.type == LightType::Directional) return inf;
    double reach = inf;
    const double peak = std::max({light.intensity.r, light.intensity.g, light.intensity.b});
    if (eps > 0.0) {
        // Solve a + b d + c d^2 = peak / eps for the positive root.
        const double a = light.attenuation.x, b = light.attenuation.y, c = light.attenuation.z;
        const double target = peak / eps;
        if (target <= a) {
            reach = 0.0;  // below the cutoff everywhere
        } else if (c > 0.0) {
            reach = (-b + std::sqrt(b * b + 4.0 * c * (target - a))) / (2.0 * c);
        } else if (b > 0.0) {
            reach = (target - a) / b;
        }
    }
    if (light.range) reach = std::min(reach, *light.range);
    return reach;
}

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
                         const ViewFrustum& frustum, double cutoff, bool keep_zero_intensity) {
    LightList list;
    list.total = lights.size();
    std::array<std::vector<GpuLight>, 3> by_type;
    const glm::dmat3 rotation(view);
    for (const Light& light : lights) {
        if (isZero(light.intensity) && !keep_zero_intensity) {
            ++list.dropped_zero;
            continue;
        }
        const glm::dvec3 position = glm::dvec3(view * glm::dvec4(light.position, 1.0));
        if (light.type != LightType::Directional &&
            !frustum.intersectsSphere(position, lightReach(light, cutoff))) {
            ++list.dropped_outside;
            continue;
        }
        GpuLight g;
        g.position_range = glm::vec4(glm::vec3(position), float(light.range.value_or(0.0)));
        const glm::dvec3 direction = glm::normalize(rotation * light.direction);
        // The cone as 1 - cos, computed here in double: float(cos(cutoff)) is 1 below 0.014
        // degrees (SPEC 4.3). Intensities beyond float range saturate instead of becoming Inf.
        g.direction_one_minus_cos_cutoff =
            glm::vec4(glm::vec3(direction), float(oneMinusCosDegrees(light.cutoff_deg)));
        g.intensity_exponent =
            glm::vec4(saturatedVec3(light.intensity), saturatedFloat(light.exponent));
        g.attenuation_one_minus_cos_inner = glm::vec4(
            saturatedVec3(light.attenuation),
            light.inner_deg ? float(oneMinusCosDegrees(*light.inner_deg)) : kUseExponent);
        by_type[std::size_t(light.type)].push_back(g);
    }
    for (std::size_t t = 0; t < 3; ++t) {
        list.per_type[t] = by_type[t].size();
        list.lights.insert(list.lights.end(), by_type[t].begin(), by_type[t].end());
    }
    list.directional_end = std::uint32_t(by_type[0].size());
    list.point_end = list.directional_end + std::uint32_t(by_type[1].size());
    list.spot_end = list.point_end + std::uint32_t(by_type[2].size());
    return list;
}

}  // namespace gbr
