// Strategy forward: no G-buffer; each fragment of each opaque object loops over all lights.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/surface.glsl"

layout(location = 0) out vec4 o_radiance;

void main() {
    Surface s = rasterSurface();
    o_radiance = vec4(finiteRadiance(totalRadiance(shadeAllLights(s))), 1.0);
}
