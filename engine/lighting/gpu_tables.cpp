#include "lighting/gpu_tables.h"

#include <algorithm>

namespace gbr {

float saturatedFloat(double x) {
    return float(std::clamp(x, -kMaxFloat, kMaxFloat));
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
