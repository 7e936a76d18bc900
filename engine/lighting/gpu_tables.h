// The scene data as the shaders see it: the light list, the material table and the frame
// uniforms, laid out exactly as shaders/common/scene_data.glsl declares them (std430/std140,
// all members vec4-sized so both layouts agree). Plain data: no GL here.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace gbr {

struct GpuLight {
    glm::vec4 position_range;         // view-space position; w: range (0 = none)
    glm::vec4 direction_cos_cutoff;   // view-space direction of travel; w: cos(cutoff)
    glm::vec4 intensity_exponent;     // rgb; w: spot exponent
    glm::vec4 attenuation_cos_inner;  // (a, b, c); w: cos(inner) or kUseExponent
};
static_assert(sizeof(GpuLight) == 64);

struct GpuMaterial {
    glm::vec4 specular_color_k_ambient;
    glm::vec4 k_diffuse_specular_shininess_model;  // model: 0 phong, 1 toon
    glm::vec4 emission_toon_bands;
    glm::vec4 color_opacity;
};
static_assert(sizeof(GpuMaterial) == 64);

struct FrameUniforms {
    glm::mat4 projection;
    glm::mat4 inverse_projection;
    glm::uvec4 light_ranges;  // ends of the directional, point and spot sub-lists
    glm::vec4 ambient;
    glm::vec4 viewport;       // width, height, 1/width, 1/height
    glm::vec4 background;
    glm::vec4 params;         // x: cutoff EPS; y: 1 for orthographic cameras
};
static_assert(sizeof(FrameUniforms) == 2 * 64 + 5 * 16);

inline constexpr float kUseExponent = 2.0f;  // GBR_USE_EXPONENT in shading.glsl

std::vector<GpuMaterial> packMaterials(const std::vector<Material>& materials);

}  // namespace gbr
