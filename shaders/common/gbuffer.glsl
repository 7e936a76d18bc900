// The G-buffer's encode and decode: the one GLSL file that knows how a layout stores a
// surface. Locations and texture units come from the layout description
// (engine/frame/gbuffer_layout.h) as GBR_GBUFFER_<NAME>_LOCATION / _UNIT defines; the layout
// itself is selected by its define (GBR_GBUFFER_FULL or GBR_GBUFFER_COMPACT). Needs
// common/shading.glsl's Surface and common/scene_data.glsl.
//
// Writers (the geometry pass) define GBR_GBUFFER_WRITER before including this file and call
// writeGBuffer(); readers (lighting, outline, decode) call readGBuffer() and friends. Both
// layouts tell a pixel without geometry by its depth: 0, the reversed-Z clear value, which no
// drawn fragment keeps (the depth test is GL_GREATER).

#if !defined(GBR_GBUFFER_FULL) && !defined(GBR_GBUFFER_COMPACT)
#error "no G-buffer layout selected (the prelude defines GBR_GBUFFER_<LAYOUT>)"
#endif

// Outside every #ifdef: the shader assembler includes a file once, where it first appears.
#include "common/srgb.glsl"

#ifdef GBR_GBUFFER_COMPACT
// ---------------------------------------------------------------- compact: the encodings
// (docs/accuracy.md, "Compact G-buffer", has the measurements that chose them)

// Octahedral normal (Meyer et al. 2010; Cigolle et al. 2014, JCGT 3(2)), each coordinate in
// [-1, 1] as an integer 0..65534 so that 0 is exact: steps of 1/32767 (GBR_OCT_SCALE, from
// engine/util/shading_constants.h through common/shading.glsl).

vec2 octWrap(vec2 v) {
    return (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

vec3 octDecode(uvec2 q) {
    vec2 p = vec2(q) / GBR_OCT_SCALE - 1.0;
    vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
    float t = max(-n.z, 0.0);
    n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
    return normalize(n);
}

// The nearest of the four integer points around the exact projection, judged by the decoded
// normal itself ("precise" encoding, Cigolle et al.): a third less worst error than rounding
// (measured 4.3e-5 against 6.4e-5 rad). Judged by |decoded - n|^2, not by dot(decoded, n),
// which at 1 - 1e-9 is the same float for every candidate.
uvec2 octEncode(vec3 n) {
    vec2 p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
    if (n.z < 0.0) p = octWrap(p);
    vec2 f = clamp(p + 1.0, 0.0, 2.0) * GBR_OCT_SCALE;
    uvec2 best = uvec2(round(f));
    vec3 e = octDecode(best) - n;
    float best_error = dot(e, e);
    for (int k = 0; k < 4; ++k) {
        uvec2 q = uvec2(min(vec2((k & 1) != 0 ? ceil(f.x) : floor(f.x), (k & 2) != 0 ? ceil(f.y) : floor(f.y)),
                            vec2(2.0 * GBR_OCT_SCALE)));
        e = octDecode(q) - n;
        if (dot(e, e) < best_error) {
            best_error = dot(e, e);
            best = q;
        }
    }
    return best;
}

// sRGB transfer (common/srgb.glsl, included above): 8 bits of C_dif spend their steps where
// tonemapped images see them.
// A colour in [0, 1] as sRGB-encoded integers of `levels` + 1 steps (255: 8 bits, 65535: 16).
uvec3 encodeColor(vec3 c, float levels) {
    c = clamp(c, 0.0, 1.0);
    return uvec3(round(vec3(srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b)) * levels));
}
vec3 decodeColor(uvec3 q, float levels) {
    vec3 s = vec3(q) / levels;
    return vec3(srgbDecode(s.r), srgbDecode(s.g), srgbDecode(s.b));
}
uint encodeUnorm(float v, float levels) { return uint(round(clamp(v, 0.0, 1.0) * levels)); }
#endif

#ifdef GBR_GBUFFER_WRITER
// ---------------------------------------------------------------- encode (geometry pass)
#ifdef GBR_GBUFFER_FULL
layout(location = GBR_GBUFFER_POSITION_LOCATION) out vec4 o_gbuffer_position;  // xyz shading-space P, w roughness
layout(location = GBR_GBUFFER_NORMAL_LOCATION) out vec4 o_gbuffer_normal;      // xyz unit N, w = material
layout(location = GBR_GBUFFER_ALBEDO_LOCATION) out vec4 o_gbuffer_albedo;      // rgb C_dif, a metallic
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(location = GBR_GBUFFER_EMISSION_LOCATION) out vec4 o_gbuffer_emission;  // rgb emission
#endif
#else
layout(location = GBR_GBUFFER_NORMAL_LOCATION) out uvec4 o_gbuffer_normal;  // oct N (2 x 16), material, roughness or C_dif.b
layout(location = GBR_GBUFFER_ALBEDO_LOCATION) out uvec4 o_gbuffer_albedo;  // sRGB C_dif and metallic, or C_dif.rg
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(location = GBR_GBUFFER_EMISSION_LOCATION) out uvec4 o_gbuffer_emission;  // sRGB emission / material emission
#endif
#endif
#ifdef GBR_WRITE_IDS
layout(location = GBR_GBUFFER_IDS_LOCATION) out uvec2 o_gbuffer_ids;  // object + 1, triangle + 1
#endif

void writeGBuffer(Surface s) {
#ifdef GBR_GBUFFER_FULL
    o_gbuffer_position = vec4(s.position, s.metallic_roughness.y);
    o_gbuffer_normal = vec4(s.normal, float(s.material));
    o_gbuffer_albedo = vec4(s.diffuse_color, s.metallic_roughness.x);
#ifdef GBR_HAS_EMISSIVE_TEXTURE
    o_gbuffer_emission = vec4(s.emission, 1.0);
#endif
#else
    // The position is not stored: the readers reconstruct it from the depth.
#ifdef GBR_HAS_METALLIC_ROUGHNESS_TEXTURE
    // C_dif in 8 bits per channel, so that metallic (8) and roughness (16) fit.
    o_gbuffer_normal = uvec4(octEncode(s.normal), s.material, encodeUnorm(s.metallic_roughness.y, 65535.0));
    o_gbuffer_albedo = uvec4(encodeColor(s.diffuse_color, 255.0), encodeUnorm(s.metallic_roughness.x, 255.0));
#else
    // Without per-pixel metallic and roughness their 24 bits give C_dif 16 bits per channel:
    // blue beside the normal, red and green as bytes of the albedo attachment.
    uvec3 c = encodeColor(s.diffuse_color, 65535.0);
    o_gbuffer_normal = uvec4(octEncode(s.normal), s.material, c.b);
    o_gbuffer_albedo = uvec4(c.r & 255u, c.r >> 8, c.g & 255u, c.g >> 8);
#endif
#ifdef GBR_HAS_EMISSIVE_TEXTURE
    // The emissive texel (in [0, 1]) as the ratio to the material's emission, which the
    // reader multiplies back in: HDR emission in 8 bits per channel.
    vec3 material_emission = materialAt(s.material).emission_toon_bands.rgb;
    vec3 texel = vec3(material_emission.r > 0.0 ? s.emission.r / material_emission.r : 0.0,
                      material_emission.g > 0.0 ? s.emission.g / material_emission.g : 0.0,
                      material_emission.b > 0.0 ? s.emission.b / material_emission.b : 0.0);
    o_gbuffer_emission = uvec4(encodeColor(texel, 255.0), 255u);
#endif
#endif
}

#ifdef GBR_WRITE_IDS
void writeGBufferIds(uint object, uint triangle) { o_gbuffer_ids = uvec2(object + 1u, triangle + 1u); }
#endif

#else
// ---------------------------------------------------------------- decode (every reader)
layout(binding = GBR_GBUFFER_DEPTH_UNIT) uniform sampler2D u_gbuffer_depth;
#ifdef GBR_GBUFFER_FULL
layout(binding = GBR_GBUFFER_POSITION_UNIT) uniform sampler2D u_gbuffer_position;
layout(binding = GBR_GBUFFER_NORMAL_UNIT) uniform sampler2D u_gbuffer_normal;
layout(binding = GBR_GBUFFER_ALBEDO_UNIT) uniform sampler2D u_gbuffer_albedo;
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(binding = GBR_GBUFFER_EMISSION_UNIT) uniform sampler2D u_gbuffer_emission;
#endif
#else
layout(binding = GBR_GBUFFER_NORMAL_UNIT) uniform usampler2D u_gbuffer_normal;
layout(binding = GBR_GBUFFER_ALBEDO_UNIT) uniform usampler2D u_gbuffer_albedo;
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(binding = GBR_GBUFFER_EMISSION_UNIT) uniform usampler2D u_gbuffer_emission;
#endif
#endif

// The reversed-Z depth (0 = background, larger = nearer).
float readGBufferDepth(ivec2 pixel) { return texelFetch(u_gbuffer_depth, pixel, 0).r; }

#ifdef GBR_GBUFFER_COMPACT
// The shading-space point of `pixel`'s centre at reversed-Z depth d, through the inverse
// projection: view space, then moved to the shading origin.
vec3 positionFromDepth(ivec2 pixel, float d) {
    vec2 ndc = (vec2(pixel) + 0.5) * u_viewport.zw * 2.0 - 1.0;
    vec4 v = u_inverse_projection * vec4(ndc, d, 1.0);
    return shadingFromView(v.xyz / v.w);
}
#endif

// The surface stored at `pixel`; false where the pixel holds no geometry (never lit).
bool readGBuffer(ivec2 pixel, out Surface s) {
    float depth = readGBufferDepth(pixel);
    if (depth == 0.0) return false;
#ifdef GBR_GBUFFER_FULL
    vec4 position_roughness = texelFetch(u_gbuffer_position, pixel, 0);
    vec4 normal_material = texelFetch(u_gbuffer_normal, pixel, 0);
    vec4 albedo_metallic = texelFetch(u_gbuffer_albedo, pixel, 0);
    s.position = position_roughness.xyz;
    s.normal = normal_material.xyz;
    s.diffuse_color = albedo_metallic.rgb;
    s.material = uint(normal_material.w);
    s.metallic_roughness = vec2(albedo_metallic.a, position_roughness.w);
#ifdef GBR_HAS_EMISSIVE_TEXTURE
    s.emission = texelFetch(u_gbuffer_emission, pixel, 0).rgb;
#endif
#else
    uvec4 normal_material = texelFetch(u_gbuffer_normal, pixel, 0);
    uvec4 albedo_metallic = texelFetch(u_gbuffer_albedo, pixel, 0);
    s.position = positionFromDepth(pixel, depth);
    s.normal = octDecode(normal_material.xy);
    s.material = normal_material.z;
#ifdef GBR_HAS_METALLIC_ROUGHNESS_TEXTURE
    s.diffuse_color = decodeColor(albedo_metallic.rgb, 255.0);
    s.metallic_roughness = vec2(float(albedo_metallic.a) / 255.0, float(normal_material.w) / 65535.0);
#else
    s.diffuse_color = decodeColor(uvec3(albedo_metallic.r | (albedo_metallic.g << 8),
                                        albedo_metallic.b | (albedo_metallic.a << 8), normal_material.w), 65535.0);
    // No material samples them per pixel: the material's factors (environmentTerm reads metallic).
    s.metallic_roughness = materialAt(s.material).metallic_roughness.xy;
#endif
#ifdef GBR_HAS_EMISSIVE_TEXTURE
    s.emission = materialAt(s.material).emission_toon_bands.rgb *
                 decodeColor(texelFetch(u_gbuffer_emission, pixel, 0).rgb, 255.0);
#endif
#endif
#ifndef GBR_HAS_EMISSIVE_TEXTURE
    s.emission = materialAt(s.material).emission_toon_bands.rgb;
#endif
    s.to_eye = directionToEye(s.position);
    return true;
}

// The unit view-space shading normal alone (the outline's crease test).
vec3 readGBufferNormal(ivec2 pixel) {
#ifdef GBR_GBUFFER_FULL
    return texelFetch(u_gbuffer_normal, pixel, 0).xyz;
#else
    return octDecode(texelFetch(u_gbuffer_normal, pixel, 0).xy);
#endif
}
#endif
