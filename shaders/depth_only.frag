// The depth-only path: the scene's surfaces drawn from any view (a light's frustum, a cube
// face, a cascade) for their depth alone, with geometry.vert. Alpha-masked materials are
// tested exactly as the geometry pass tests them (common/surface.glsl's colour and alpha);
// blended ones are not drawn (the caller draws SurfaceSet::Opaque). No colour output.
#include "common/bindings.glsl"
#include "common/scene_data.glsl"
#include "common/shading.glsl"
#include "common/surface.glsl"

void main() {
    if (diffuseColorAndAlpha().a < u_alpha_cutoff) discard;
}
