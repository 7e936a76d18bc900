// Geometry pass, `full` layout: float view-space position and normal, float C_dif, and the
// material index, so the lighting pass sees exactly what the forward path would compute.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/surface.glsl"

layout(location = 0) out vec4 o_position;  // xyz view-space position
layout(location = 1) out vec4 o_normal;    // xyz unit view-space normal, w material index
layout(location = 2) out vec4 o_albedo;    // rgb C_dif
#ifdef GBR_HAS_EMISSIVE_TEXTURE
layout(location = 4) out vec4 o_emission;  // rgb emission x emissive texture
#endif
#ifdef GBR_WRITE_IDS
layout(location = 3) out uvec2 o_ids;      // object + 1, triangle index + 1 (0 = background)
uniform uint u_object;
#endif

void main() {
    Surface s = rasterSurface();
    o_position = vec4(s.position, 1.0);
    o_normal = vec4(s.normal, float(s.material));
    o_albedo = vec4(s.diffuse_color, 1.0);
#ifdef GBR_HAS_EMISSIVE_TEXTURE
    o_emission = vec4(s.emission, 1.0);
#endif
#ifdef GBR_WRITE_IDS
    o_ids = uvec2(u_object + 1u, uint(gl_PrimitiveID) + 1u);
#endif
}
