// Geometry pass: the rasterised surface (common/surface.glsl) encoded into the G-buffer by
// common/gbuffer.glsl, whichever layout the frame uses.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/surface.glsl"
#define GBR_GBUFFER_WRITER
#include "common/gbuffer.glsl"

#ifdef GBR_WRITE_IDS
uniform uint u_object;
#endif

void main() {
    writeGBuffer(rasterSurface());
#ifdef GBR_WRITE_IDS
    writeGBufferIds(u_object, uint(gl_PrimitiveID));
#endif
}
