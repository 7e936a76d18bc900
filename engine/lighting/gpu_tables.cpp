#include "lighting/gpu_tables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gbr {

double oneMinusCosDegrees(double deg) {
    constexpr double kRadians = std::numbers::pi / 180.0;
    // cos <= 1/2 from 60 degrees: no cancellation. cos(theta) as sin(90 - theta), because
    // 90 - deg is exact there, so 90 degrees gives exactly 1 (1 - cos(pi / 2) would round to
    // 1 - 1.1e-16 in double and exclude cos_phi = 0 from a 90-degree cone).
    if (deg >= 60.0) return 1.0 - std::sin((90.0 - deg) * kRadians);
    const double half_sine = std::sin(0.5 * deg * kRadians);
    return 2.0 * half_sine * half_sine;
}

float saturatedFloat(double x) {
    constexpr double kMax = std::numeric_limits<float>::max();
    return float(std::clamp(x, -kMax, kMax));
}

glm::vec3 saturatedVec3(const glm::dvec3& v) {
    return {saturatedFloat(v.x), saturatedFloat(v.y), saturatedFloat(v.z)};
}

std::vector<GpuMaterial> packMaterials(const std::vector<Material>& materials) {
    std::vector<GpuMaterial> packed;
    packed.reserve(materials.size());
    for (const Material& m : materials) {
        GpuMaterial g;
        // Saturated: a value beyond float range must not become Inf (4.3), nor an Inf
        // shininess meet 1 - r.v = 0 as inf * 0.
        g.specular_color_k_ambient =
            glm::vec4(saturatedVec3(m.specular_color), saturatedFloat(m.k_ambient));
        g.k_diffuse_specular_shininess_model =
            glm::vec4(saturatedFloat(m.k_diffuse), saturatedFloat(m.k_specular),
                      saturatedFloat(m.shininess), m.model == ShadingModel::Toon ? 1.0f : 0.0f);
        g.emission_toon_bands = glm::vec4(saturatedVec3(m.emission), float(m.toon_bands));
        g.color_opacity = glm::vec4(glm::vec3(m.color), float(m.opacity));
        g.metallic_roughness = glm::vec4(float(m.metallic), float(m.roughness),
                                         m.metallic_roughness_texture.valid() ? 1.0f : 0.0f, 0.0f);
        packed.push_back(g);
    }
    return packed;
}

}  // namespace gbr
