// The scene data every lighting shader reads: lights, the material table and per-frame values.
// Layouts are std430/std140 and mirrored by engine/lighting/gpu_tables.h (static_asserts there).

struct GpuLight {
    vec4 position_range;       // shading-space position (point, spot); w: range, 0 = none
    vec4 direction_one_minus_cos_cutoff; // unit direction of travel, view axes (directional, spot); w: 1 - cos(cutoff), stable in double
    vec4 intensity_exponent;   // rgb intensity; w: spot exponent
    vec4 attenuation_one_minus_cos_inner; // (a, b, c); w: 1 - cos(inner) for the smooth cone, or 2 = use exponent
};

struct GpuMaterial {
    vec4 specular_color_k_ambient; // rgb C_spec; w k_ambient
    vec4 k_diffuse_specular_shininess_model; // x k_d, y k_s, z shininess, w model (0 phong, 1 toon)
    vec4 emission_toon_bands;  // rgb emission; w toon bands
    vec4 color_opacity;        // rgb material colour (forward path); w opacity
    vec4 metallic_roughness;   // x metallic, y roughness factor; z 1: Phong terms per pixel from a metallicRoughness texture
};

layout(std430, binding = GBR_BINDING_LIGHTS) readonly buffer LightBuffer {
    GpuLight u_lights[];
};

layout(std430, binding = GBR_BINDING_MATERIALS) readonly buffer MaterialBuffer {
    GpuMaterial u_materials[];
};

layout(std140, binding = GBR_BINDING_FRAME) uniform FrameUniforms {
    mat4 u_projection;          // view -> clip (reversed-Z)
    mat4 u_inverse_projection;
    uvec4 u_light_ranges;       // x: end of directional, y: end of point, z: end of spot lights
    vec4 u_ambient;             // rgb scene ambient I_a
    vec4 u_viewport;            // width, height, 1/width, 1/height
    vec4 u_background;          // rgb background
    vec4 u_params;              // x: light cutoff EPS of 4.4 (0 = exact); y: 1 for orthographic cameras
    vec4 u_eye;                 // xyz: the eye in shading space
};

// Shading space (SPEC 4.3) has view space's axes and an origin near the visible geometry,
// chosen per frame on the CPU (engine/frame/shading_origin.h): lights and G-buffer positions
// live there and the eye sits at u_eye.xyz, so a view-space point is p - u_eye.xyz.
vec3 viewFromShading(vec3 p) { return p - u_eye.xyz; }
vec3 shadingFromView(vec3 p) { return p + u_eye.xyz; }
// The distance along the view axis (> 0 in front of the eye) of a shading-space point.
float viewDepthOf(vec3 p) { return u_eye.z - p.z; }
