// Tonemap pass (gbr view's final image): the HDR radiance to the 8-bit display target with
// the scene's exposure and operator and the sRGB encoding, exactly as `gbr render` encodes
// a PNG on the CPU (common/display.glsl mirrors engine/image/tonemap.cpp).
#include "common/display.glsl"

layout(binding = 0) uniform sampler2D u_radiance;
uniform float u_exposure;
uniform int u_tonemap;  // GBR_TONEMAP_*

layout(location = 0) out vec4 o_display;

void main() {
    vec3 radiance = texelFetch(u_radiance, ivec2(gl_FragCoord.xy), 0).rgb;
    o_display = vec4(encodeDisplay8(radiance, u_exposure, u_tonemap), 1.0);
}
