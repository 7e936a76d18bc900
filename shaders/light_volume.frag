// Strategy volumes: one light at one pixel, for each back face of its proxy in front of
// which the pixel's surface lies (the depth test). Shades with the same per-light function as
// every other strategy (common/shading.glsl's addLocalLight) and adds, by blending, the
// light's diffuse and specular into the radiance and the dump's terms, and 1 into the
// light-count channel. Ambient, emission and directional lights come from the fullscreen
// lighting pass before it (deferred_lighting.frag with point and spot lights compiled out).
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/gbuffer.glsl"

// The depth test before the shader, not after: a fragment behind its surface never runs, so
// it neither costs a shading nor counts (the counter's atomic is a side effect a late depth
// test would not undo). Depth writes are off, so nothing else changes.
layout(early_fragment_tests) in;

flat in uint v_light;

layout(location = 0) out vec4 o_radiance;
#ifdef GBR_WRITE_TERMS
layout(location = 1) out vec4 o_ambient;
layout(location = 2) out vec4 o_diffuse;
layout(location = 3) out vec4 o_specular;
layout(location = 4) out vec4 o_emission;
layout(location = 5) out vec4 o_light_count;
#endif

// Pixel-light pairs evaluated (deferred_lighting.frag's counter): one per fragment here.
layout(std430, binding = GBR_BINDING_COUNTERS) buffer Counters {
    uint u_pairs_lo;
    uint u_pairs_hi;
};

void main() {
    Surface s;
    if (!readGBuffer(ivec2(gl_FragCoord.xy), s)) discard;  // background: never lit
    GpuMaterial m = surfaceMaterial(s);
    LightingTerms terms;
    terms.ambient = vec3(0.0);
    terms.diffuse = vec3(0.0);
    terms.specular = vec3(0.0);
    terms.emission = vec3(0.0);
    addLocalLight(lightAt(v_light), lightKindAt(v_light), s, m, terms);
    uint before = atomicAdd(u_pairs_lo, 1u);
    if (before == 0xffffffffu) atomicAdd(u_pairs_hi, 1u);
    // Alpha 0: blending leaves the lighting pass's coverage alpha as it is.
    o_radiance = vec4(terms.diffuse + terms.specular, 0.0);
#ifdef GBR_WRITE_TERMS
    o_ambient = vec4(0.0);
    o_diffuse = vec4(terms.diffuse, 0.0);
    o_specular = vec4(terms.specular, 0.0);
    o_emission = vec4(0.0);
#ifdef GBR_HAS_SHADOWS
    o_light_count = vec4(1.0, float(g_shadowed_lights), 0.0, 0.0);  // y: shadowed (SPEC 7), summed by blending
#else
    o_light_count = vec4(1.0, 0.0, 0.0, 0.0);
#endif
#endif
}
