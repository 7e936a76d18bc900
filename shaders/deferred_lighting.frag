// Lighting pass, strategy deferred-naive: every covered pixel loops over every light.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/gbuffer.glsl"

layout(location = 0) out vec4 o_radiance;
#ifdef GBR_WRITE_TERMS
// gbr dump: the four terms of 4.2 and the number of lights evaluated, from the same
// evaluation as the radiance, so their sum is the pixel by construction.
layout(location = 1) out vec4 o_ambient;
layout(location = 2) out vec4 o_diffuse;
layout(location = 3) out vec4 o_specular;
layout(location = 4) out vec4 o_emission;
layout(location = 5) out vec4 o_light_count;
#endif

void main() {
    Surface s;
    if (!readGBuffer(ivec2(gl_FragCoord.xy), s)) discard;  // no geometry: keeps the background, never lit
    LightingTerms terms = shadeAllLights(s);
    o_radiance = vec4(finiteRadiance(totalRadiance(terms)), 1.0);
#ifdef GBR_WRITE_TERMS
    o_ambient = vec4(finiteRadiance(terms.ambient), 1.0);
    o_diffuse = vec4(finiteRadiance(terms.diffuse), 1.0);
    o_specular = vec4(finiteRadiance(terms.specular), 1.0);
    o_emission = vec4(finiteRadiance(terms.emission), 1.0);
    o_light_count = vec4(float(u_light_ranges.z), 0.0, 0.0, 1.0);  // every pixel loops over all
#endif
}
