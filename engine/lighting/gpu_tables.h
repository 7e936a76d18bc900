// The scene data as the shaders see it: the light list, the material table and the frame
// uniforms, laid out exactly as shaders/common/scene_data.glsl declares them (std430/std140,
// all members vec4-sized so both layouts agree). Plain data: no GL here.
#pragma once

#include "scene/scene.h"
#include "util/light_kinds.h"
#include "util/shading_constants.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace gbr {

struct GpuLight {
    glm::vec4 position_range;         // shading-space position; w: range (0 = none)
    glm::vec4 direction_one_minus_cos_cutoff;   // direction of travel (view axes); w: 1 - cos(cutoff)
    glm::vec4 intensity_exponent;     // rgb; w: spot exponent
    glm::vec4 attenuation_one_minus_cos_inner;  // (a, b, c); w: 1 - cos(inner) or kUseExponent (util/shading_constants.h)
    // Per-light extras, so that a new per-light field needs no new stride: x the light's
    // shadow map (kNoShadowMap: none; [shadows]); y, z, w free (a future kind's shape).
    glm::vec4 extras;
};
static_assert(sizeof(GpuLight) == kGpuLightTexels * sizeof(glm::vec4));
inline constexpr float kNoShadowMap = -1.0f;

struct GpuMaterial {
    glm::vec4 specular_color_k_ambient;
    glm::vec4 k_diffuse_specular_shininess_model;  // model: 0 phong, 1 toon
    glm::vec4 emission_toon_bands;
    glm::vec4 color_opacity;
    // x metallic, y roughness factor; z 1 where a metallicRoughness texture is sampled per
    // pixel (the Phong terms are then derived per pixel, scene/metallic_roughness.h), else 0.
    glm::vec4 metallic_roughness;
};
static_assert(sizeof(GpuMaterial) == 80);

struct FrameUniforms {
    glm::mat4 projection;
    glm::mat4 inverse_projection;
    glm::uvec4 light_ranges;  // the end of each kind's run (LightList::ends); unused entries 0
    glm::vec4 ambient;        // rgb I_a; w I_env (Scene::environment)
    glm::vec4 viewport;       // width, height, 1/width, 1/height
    glm::vec4 background;
    glm::vec4 params;         // x: cutoff EPS; y: 1 for orthographic cameras
    // xyz: the eye in shading space (SPEC 4.3: view space moved to an origin near the visible
    // geometry, frame/shading_origin.h), so view = shading - eye; w unused.
    glm::vec4 eye;
};
static_assert(sizeof(FrameUniforms) == 2 * 64 + 6 * 16);

// The cone's 1 - cos(cutoff) and 1 - cos(inner) come from oneMinusCosDegrees and the marker
// kUseExponent, both in util/shading_constants.h.
// A double as float, saturated at the largest finite float (never Inf: SPEC 4.3).
float saturatedFloat(double x);
glm::vec3 saturatedVec3(const glm::dvec3& v);

std::vector<GpuMaterial> packMaterials(const std::vector<Material>& materials);

}  // namespace gbr
