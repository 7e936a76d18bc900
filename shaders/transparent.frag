// Forward transparency: a transparent fragment lit by the same code as every other surface
// (common/shading.glsl), output with its alpha for "over" blending into the HDR target.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/surface.glsl"

layout(location = 0) out vec4 o_radiance;  // rgb radiance, a = coverage of this layer

void main() {
    Surface s = rasterSurface();  // also applies an alpha mask, as the reference does
    // opacity x texture alpha x vertex alpha, clamped as the reference clamps it.
    float alpha = clamp(diffuseColorAndAlpha().a, 0.0, 1.0);
    o_radiance = vec4(finiteRadiance(totalRadiance(shadeAllLights(s))), alpha);
}
