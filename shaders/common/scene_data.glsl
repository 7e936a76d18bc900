// The scene data every lighting shader reads: lights, the material table and per-frame values.
// Layouts are std430/std140 and mirrored by engine/lighting/gpu_tables.h (static_asserts there).
// The light kinds (GBR_LIGHT_DIRECTIONAL, GBR_LIGHT_POINT, GBR_LIGHT_SPOT: the index of each
// kind's run in the light table) and the record's stride GBR_LIGHT_TEXELS are generated from
// engine/util/light_kinds.h.
#include "generated/light_kinds.glsl"

struct GpuLight {
    vec4 position_range;       // shading-space position (point, spot); w: range, 0 = none
    vec4 direction_one_minus_cos_cutoff; // unit direction of travel, view axes (directional, spot); w: 1 - cos(cutoff), stable in double
    vec4 intensity_exponent;   // rgb intensity; w: spot exponent
    vec4 attenuation_one_minus_cos_inner; // (a, b, c); w: 1 - cos(inner) for the smooth cone, or 2 = use exponent
    vec4 extras;               // x: shadow-map index (-1: none); y, z, w: free for a kind's shape
};

struct GpuMaterial {
    vec4 specular_color_k_ambient; // rgb C_spec; w k_ambient
    vec4 k_diffuse_specular_shininess_model; // x k_d, y k_s, z shininess, w model (0 phong, 1 toon)
    vec4 emission_toon_bands;  // rgb emission; w toon bands
    vec4 color_opacity;        // rgb material colour (forward path); w opacity
    vec4 metallic_roughness;   // x metallic, y roughness factor; z 1: Phong terms per pixel from a metallicRoughness texture
};

// The tables are buffer textures, read with texelFetch: on llvmpipe a fetch at a per-pixel
// index is a vector gather, where a storage-buffer load loops over the SIMD lanes
// (docs/light-culling.md, "The shaders' reach test"). Each accessor fetches only what its
// caller uses: the compiler drops the fetches of unused members.
layout(binding = GBR_UNIT_LIGHT_TABLE) uniform samplerBuffer u_light_table;      // GBR_LIGHT_TEXELS texels a light
layout(binding = GBR_UNIT_LIGHT_REACH_TABLE) uniform samplerBuffer u_light_reach; // 1 texel a light
layout(binding = GBR_UNIT_MATERIAL_TABLE) uniform samplerBuffer u_material_table; // 5 texels a material

GpuLight lightAt(uint index) {
    int t = int(index) * GBR_LIGHT_TEXELS;
    GpuLight light;
    light.position_range = texelFetch(u_light_table, t);
    light.direction_one_minus_cos_cutoff = texelFetch(u_light_table, t + 1);
    light.intensity_exponent = texelFetch(u_light_table, t + 2);
    light.attenuation_one_minus_cos_inner = texelFetch(u_light_table, t + 3);
    light.extras = texelFetch(u_light_table, t + 4);
    return light;
}

// The light's padded reach sphere in shading space: xyz the centre, w the squared radius
// (engine/lighting/light_bounds.h shaderReachSphere). Outside it the light adds exactly zero.
vec4 lightReachAt(uint index) {
    return texelFetch(u_light_reach, int(index));
}

GpuMaterial materialAt(uint index) {
    int t = int(index) * 5;
    GpuMaterial m;
    m.specular_color_k_ambient = texelFetch(u_material_table, t);
    m.k_diffuse_specular_shininess_model = texelFetch(u_material_table, t + 1);
    m.emission_toon_bands = texelFetch(u_material_table, t + 2);
    m.color_opacity = texelFetch(u_material_table, t + 3);
    m.metallic_roughness = texelFetch(u_material_table, t + 4);
    return m;
}

layout(std140, binding = GBR_BINDING_FRAME) uniform FrameUniforms {
    mat4 u_projection;          // view -> clip (reversed-Z)
    mat4 u_inverse_projection;
    uvec4 u_light_ranges;       // the end of each kind's run: [GBR_LIGHT_DIRECTIONAL] directional, ...
    vec4 u_ambient;             // rgb scene ambient I_a; w: I_env, the environment metals reflect (0 = none)
    vec4 u_viewport;            // width, height, 1/width, 1/height
    vec4 u_background;          // rgb background
    vec4 u_params;              // x: light cutoff EPS of 4.4 (0 = exact); y: 1 for orthographic cameras
    vec4 u_eye;                 // xyz: the eye in shading space
};

// The lights of `kind` (a GBR_LIGHT_* constant) are [lightsBegin(kind), lightsEnd(kind)).
uint lightsEnd(uint kind) { return u_light_ranges[kind]; }
uint lightsBegin(uint kind) { return kind == 0u ? 0u : u_light_ranges[kind - 1u]; }
// The kind whose run holds light `index`.
uint lightKindAt(uint index) {
    uint kind = 0u;
    for (uint k = 0u; k + 1u < GBR_LIGHT_KIND_COUNT; ++k) kind += uint(index >= u_light_ranges[k]);
    return kind;
}

// Shading space (SPEC 4.3) has view space's axes and an origin near the visible geometry,
// chosen per frame on the CPU (engine/frame/shading_origin.h): lights and G-buffer positions
// live there and the eye sits at u_eye.xyz, so a view-space point is p - u_eye.xyz.
vec3 viewFromShading(vec3 p) { return p - u_eye.xyz; }
vec3 shadingFromView(vec3 p) { return p + u_eye.xyz; }
// The distance along the view axis (> 0 in front of the eye) of a shading-space point.
float viewDepthOf(vec3 p) { return u_eye.z - p.z; }
