// Lighting pass, strategy deferred-naive: every covered pixel loops over every light.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"

layout(binding = GBR_UNIT_GBUFFER_POSITION) uniform sampler2D u_gbuffer_position;
layout(binding = GBR_UNIT_GBUFFER_NORMAL) uniform sampler2D u_gbuffer_normal;
layout(binding = GBR_UNIT_GBUFFER_ALBEDO) uniform sampler2D u_gbuffer_albedo;
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(binding = GBR_UNIT_GBUFFER_EMISSION) uniform sampler2D u_gbuffer_emission;
#endif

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
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 position = texelFetch(u_gbuffer_position, pixel, 0);
    if (position.w == 0.0) discard;  // no geometry: keeps the background, never lit
    vec4 normal_material = texelFetch(u_gbuffer_normal, pixel, 0);
    Surface s;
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
