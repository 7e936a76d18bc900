// The G-buffer's encode and decode: the one GLSL file that knows how a layout stores a
// surface. Locations and texture units come from the layout description
// (engine/frame/gbuffer_layout.h) as GBR_GBUFFER_<NAME>_LOCATION / _UNIT defines; the layout
// itself is selected by its define (GBR_GBUFFER_FULL). Needs common/shading.glsl's Surface.
//
// Writers (the geometry pass) define GBR_GBUFFER_WRITER before including this file and call
// writeGBuffer(); readers (lighting, outline, decode) call readGBuffer() and friends.

#ifndef GBR_GBUFFER_FULL
#error "no G-buffer layout selected (the prelude defines GBR_GBUFFER_<LAYOUT>)"
#endif

#ifdef GBR_GBUFFER_WRITER
// ---------------------------------------------------------------- encode (geometry pass)
layout(location = GBR_GBUFFER_POSITION_LOCATION) out vec4 o_gbuffer_position;  // xyz view-space P, w = 1
layout(location = GBR_GBUFFER_NORMAL_LOCATION) out vec4 o_gbuffer_normal;      // xyz unit N, w = material
layout(location = GBR_GBUFFER_ALBEDO_LOCATION) out vec4 o_gbuffer_albedo;      // rgb C_dif
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(location = GBR_GBUFFER_EMISSION_LOCATION) out vec4 o_gbuffer_emission;  // rgb emission
#endif
#ifdef GBR_WRITE_IDS
layout(location = GBR_GBUFFER_IDS_LOCATION) out uvec2 o_gbuffer_ids;  // object + 1, triangle + 1
#endif

void writeGBuffer(Surface s) {
    o_gbuffer_position = vec4(s.position, 1.0);
    o_gbuffer_normal = vec4(s.normal, float(s.material));
    o_gbuffer_albedo = vec4(s.diffuse_color, 1.0);
#ifdef GBR_HAS_EMISSIVE_TEXTURE
    o_gbuffer_emission = vec4(s.emission, 1.0);
#endif
}

#ifdef GBR_WRITE_IDS
void writeGBufferIds(uint object, uint triangle) { o_gbuffer_ids = uvec2(object + 1u, triangle + 1u); }
#endif

#else
// ---------------------------------------------------------------- decode (every reader)
layout(binding = GBR_GBUFFER_POSITION_UNIT) uniform sampler2D u_gbuffer_position;
layout(binding = GBR_GBUFFER_NORMAL_UNIT) uniform sampler2D u_gbuffer_normal;
layout(binding = GBR_GBUFFER_ALBEDO_UNIT) uniform sampler2D u_gbuffer_albedo;
layout(binding = GBR_GBUFFER_DEPTH_UNIT) uniform sampler2D u_gbuffer_depth;
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(binding = GBR_GBUFFER_EMISSION_UNIT) uniform sampler2D u_gbuffer_emission;
#endif

// The surface stored at `pixel`; false where the pixel holds no geometry (never lit).
bool readGBuffer(ivec2 pixel, out Surface s) {
    vec4 position = texelFetch(u_gbuffer_position, pixel, 0);
    if (position.w == 0.0) return false;
    vec4 normal_material = texelFetch(u_gbuffer_normal, pixel, 0);
    s.position = position.xyz;
    s.normal = normal_material.xyz;
    s.to_eye = directionToEye(s.position);
    s.diffuse_color = texelFetch(u_gbuffer_albedo, pixel, 0).rgb;
    s.material = uint(normal_material.w);
#ifdef GBR_HAS_EMISSIVE_TEXTURE
    s.emission = texelFetch(u_gbuffer_emission, pixel, 0).rgb;
#else
    s.emission = u_materials[s.material].emission_toon_bands.rgb;
#endif
    return true;
}

// The unit view-space shading normal alone (the outline's crease test).
vec3 readGBufferNormal(ivec2 pixel) { return texelFetch(u_gbuffer_normal, pixel, 0).xyz; }

// The reversed-Z depth (0 = background, larger = nearer).
float readGBufferDepth(ivec2 pixel) { return texelFetch(u_gbuffer_depth, pixel, 0).r; }
#endif
