// Decode pass (gbr dump, and the viewer's debug views): the G-buffer of any layout turned
// into world-space P and N and C_dif, through common/gbuffer.glsl's decode, so that nothing
// on the CPU knows an encoding. Shading space to world is composed in double on the CPU.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/gbuffer.glsl"

uniform mat4 u_shading_to_world;

layout(location = 0) out vec4 o_world_position;  // xyz world P, w = distance along the view axis
layout(location = 1) out vec4 o_world_normal;    // xyz world unit N, w = material index
layout(location = 2) out vec4 o_albedo;          // rgb C_dif, a = 1

void main() {
    Surface s;
    if (!readGBuffer(ivec2(gl_FragCoord.xy), s)) discard;  // background keeps the clear values
    o_world_position = vec4((u_shading_to_world * vec4(s.position, 1.0)).xyz, viewDepthOf(s.position));
    o_world_normal = vec4(normalize(mat3(u_shading_to_world) * s.normal), float(s.material));
    o_albedo = vec4(s.diffuse_color, 1.0);
}
