// The shadow-map pass (passes/shadow_pass.h): the scene's opaque and alpha-masked surfaces
// drawn from a light's view with geometry.vert, whose v_position is then the light's view
// space (the view's shading origin is 0). Stores the distance the lookup compares against
// (shaders/common/shading.glsl, lightVisibility): from the light (spot, point) or along the
// view axis (directional, u_shadow_axial). Masked materials are tested as the geometry pass
// tests them (common/surface.glsl).
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/surface.glsl"

uniform int u_shadow_axial;

layout(location = 0) out float o_distance;

void main() {
    if (diffuseColorAndAlpha().a < u_alpha_cutoff) discard;
    o_distance = u_shadow_axial == 1 ? -v_position.z : length(v_position);
}
