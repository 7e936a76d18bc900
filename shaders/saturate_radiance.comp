// Strategy volumes: additive blending sums each light's finite share in float, and a sum past
// the largest float becomes +Inf, where every other strategy saturates its sum at FLT_MAX
// (4.3, common/shading.glsl's finiteRadiance). This pass gives the blended targets the same
// saturation, in place (each invocation reads and writes its own pixel).
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform image2D u_target;
uniform uvec2 u_size;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), u_size))) return;
    vec4 v = imageLoad(u_target, p);
    if (any(isinf(v.rgb))) imageStore(u_target, p, vec4(finiteRadiance(v.rgb), v.a));
}
