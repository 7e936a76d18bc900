// Transforms a mesh into view space for the rasteriser and into shading space (view axes, an
// origin near the visible geometry) for the lighting: both matrices are composed in double on
// the CPU, so the vertex data never meets large coordinates (4.3).
#include "common/bindings.glsl"
#include "common/scene_data.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;  // xyz tangent, w handedness; zero = none
layout(location = 3) in vec2 a_uv0;
layout(location = 4) in vec2 a_uv1;
layout(location = 5) in vec4 a_color;

uniform mat4 u_model_view;
uniform mat4 u_model_shading;  // model -> shading space: model-view moved by -shading origin
uniform mat4 u_normal_matrix;  // inverse transpose of model-view (upper 3x3 used)
uniform float u_det_sign;      // sign of det(model): a mirrored instance flips its bitangent
// View -> clip of the view being drawn: the camera's (the frame block's u_projection), or a
// light's frustum, a cube face or a cascade (passes/draw_surfaces.h).
uniform mat4 u_draw_projection;

out vec3 v_position;  // shading space
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv0;
out vec2 v_uv1;
out vec4 v_color;

void main() {
    vec4 shading_position = u_model_shading * vec4(a_position, 1.0);
    v_position = shading_position.xyz;
    v_normal = mat3(u_normal_matrix) * a_normal;
    // Tangents follow the surface, so they transform with model-view itself.
    v_tangent = vec4(mat3(u_model_view) * a_tangent.xyz, a_tangent.w * u_det_sign);
    v_uv0 = a_uv0;
    v_uv1 = a_uv1;
    v_color = a_color;
    gl_Position = u_draw_projection * (u_model_view * vec4(a_position, 1.0));
}
