// Lighting pass of the deferred strategies: deferred-naive loops over every light; tiled and
// clustered (GBR_LIGHT_LISTS 1 or 2) over their cell's list (common/light_lists.glsl); volumes
// over the directional lights alone (point and spot compiled out), before its light volumes.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/gbuffer.glsl"
#ifdef GBR_LIGHT_LISTS
#include "common/light_lists.glsl"
#endif
#ifdef GBR_ENCODE_DISPLAY
// The lighting pass writes the display image itself (passes/lighting_pass.h): the radiance
// goes through the tonemap pass's own encoding, so the bytes are the ones it would write.
#include "common/display.glsl"
uniform float u_exposure;
uniform int u_tonemap;  // GBR_TONEMAP_*
#endif

layout(location = 0) out vec4 o_radiance;
#ifdef GBR_WRITE_TERMS
// gbr dump: the four terms of 4.2, the number of lights evaluated and (y) the number of
// shadow-casting lights that reach the pixel but are occluded, from the same
// evaluation as the radiance, so their sum is the pixel by construction.
layout(location = 1) out vec4 o_ambient;
layout(location = 2) out vec4 o_diffuse;
layout(location = 3) out vec4 o_specular;
layout(location = 4) out vec4 o_emission;
layout(location = 5) out vec4 o_light_count;
#endif

// Pixel-light pairs evaluated, summed over the frame: a 64-bit count in two words (a wrap of
// the low word carries into the high one), for --stats and the benchmark.
layout(std430, binding = GBR_BINDING_COUNTERS) buffer Counters {
    uint u_pairs_lo;
    uint u_pairs_hi;
};

void main() {
    Surface s;
    ivec2 pixel = ivec2(gl_FragCoord.xy);
#ifdef GBR_ENCODE_DISPLAY
    if (!readGBuffer(pixel, s)) {  // no geometry: the background, never lit
        o_radiance = vec4(encodeDisplay8(u_background.rgb, u_exposure, u_tonemap), 1.0);
        return;
    }
#else
    if (!readGBuffer(pixel, s)) discard;  // no geometry: keeps the background, never lit
#endif
#ifdef GBR_LIGHT_LISTS
    uint evaluated;
    LightingTerms terms = shadeListedLights(s, lightCell(pixel, viewDepthOf(s.position)), evaluated);
#else
    LightingTerms terms = shadeAllLights(s);
    // Every light of each type whose loop is compiled in, at every pixel (strategy volumes
    // compiles point and spot lights out: its light volumes evaluate them).
    uint evaluated = 0u;
#ifdef GBR_HAS_DIRECTIONAL
    evaluated += lightsEnd(GBR_LIGHT_DIRECTIONAL) - lightsBegin(GBR_LIGHT_DIRECTIONAL);
#endif
#ifdef GBR_HAS_POINT
    evaluated += lightsEnd(GBR_LIGHT_POINT) - lightsBegin(GBR_LIGHT_POINT);
#endif
#ifdef GBR_HAS_SPOT
    evaluated += lightsEnd(GBR_LIGHT_SPOT) - lightsBegin(GBR_LIGHT_SPOT);
#endif
#endif
    uint before = atomicAdd(u_pairs_lo, evaluated);
    if (before + evaluated < before) atomicAdd(u_pairs_hi, 1u);
#ifdef GBR_ENCODE_DISPLAY
    o_radiance = vec4(encodeDisplay8(finiteRadiance(totalRadiance(terms)), u_exposure, u_tonemap), 1.0);
#else
    o_radiance = vec4(finiteRadiance(totalRadiance(terms)), 1.0);
#endif
#ifdef GBR_WRITE_TERMS
    o_ambient = vec4(finiteRadiance(terms.ambient), 1.0);
    o_diffuse = vec4(finiteRadiance(terms.diffuse), 1.0);
    o_specular = vec4(finiteRadiance(terms.specular), 1.0);
    o_emission = vec4(finiteRadiance(terms.emission), 1.0);
#ifdef GBR_HAS_SHADOWS
    o_light_count = vec4(float(evaluated), float(g_shadowed_lights), 0.0, 1.0);  // y: shadowed (SPEC 7)
#else
    o_light_count = vec4(float(evaluated), 0.0, 0.0, 1.0);
#endif
#endif
}
