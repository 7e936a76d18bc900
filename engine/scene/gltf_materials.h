// glTF metallic-roughness materials -> gbr's Phong materials (docs/gltf.md has the formulas).
#pragma once

#include "scene/gltf_context.h"

#include <glm/glm.hpp>

#include <optional>

namespace gbr::gltf {

struct PhongTerms {
    glm::dvec3 specular_color{1.0};
    double k_ambient = 0.1;
    double k_diffuse = 0.6;
    double k_specular = 0.3;
    double shininess = 12.0;
};

// The energy-conserving rule: k_ambient + k_diffuse + k_specular <= 1 for every input, all
// colours in [0,1]. Inputs are clamped to [0,1] first.
PhongTerms phongFromMetallicRoughness(const glm::dvec3& base_color, double metallic,
                                      double roughness);

// The Scene::materials index of glTF material `index`, imported on first use with its
// textures. -1 (a primitive without material) maps to materials[0], the scene's default.
Result<int> importMaterial(Context& ctx, int index);

// The UV set of glTF material `index`'s normal map, or nullopt without one: the primitive code
// computes tangents from it when the file gives none.
std::optional<int> normalMapTexcoord(const Context& ctx, int index);

}  // namespace gbr::gltf
