// glTF's metallic-roughness parameters as gbr's Phong terms (docs/gltf.md has the formulas
// and why): the one rule, used per material by the glTF loader and per pixel by the CPU
// reference; shaders/common/metallic_roughness.glsl is its float mirror for the GPU. No GL.
#pragma once

#include <glm/glm.hpp>

namespace gbr {

struct PhongTerms {
    glm::dvec3 specular_color{1.0};
    double k_ambient = 0.1;
    double k_diffuse = 0.6;
    double k_specular = 0.3;
    double shininess = 12.0;
};

// The energy-conserving rule: k_ambient + k_diffuse + k_specular <= 1 for every input, all
// colours in [0,1]. Inputs are clamped to [0,1] first. `base_color` is what a metal reflects.
PhongTerms phongFromMetallicRoughness(const glm::dvec3& base_color, double metallic,
                                      double roughness);

}  // namespace gbr
