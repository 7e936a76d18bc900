// Lighting pass, strategy deferred-naive: every covered pixel loops over every light.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"

layout(binding = GBR_UNIT_GBUFFER_POSITION) uniform sampler2D u_gbuffer_position;
layout(binding = GBR_UNIT_GBUFFER_NORMAL) uniform sampler2D u_gbuffer_normal;
layout(binding = GBR_UNIT_GBUFFER_ALBEDO) uniform sampler2D u_gbuffer_albedo;

layout(location = 0) out vec4 o_radiance;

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
    o_radiance = vec4(finiteRadiance(totalRadiance(shadeAllLights(s))), 1.0);
}
