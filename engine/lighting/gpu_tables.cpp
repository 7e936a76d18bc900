#include "lighting/gpu_tables.h"

namespace gbr {

std::vector<GpuMaterial> packMaterials(const std::vector<Material>& materials) {
    std::vector<GpuMaterial> packed;
    packed.reserve(materials.size());
    for (const Material& m : materials) {
        GpuMaterial g;
        g.specular_color_k_ambient = glm::vec4(glm::vec3(m.specular_color), float(m.k_ambient));
        g.k_diffuse_specular_shininess_model =
            glm::vec4(float(m.k_diffuse), float(m.k_specular), float(m.shininess),
                      m.model == ShadingModel::Toon ? 1.0f : 0.0f);
        g.emission_toon_bands = glm::vec4(glm::vec3(m.emission), float(m.toon_bands));
        g.color_opacity = glm::vec4(glm::vec3(m.color), float(m.opacity));
        packed.push_back(g);
    }
    return packed;
}

}  // namespace gbr
