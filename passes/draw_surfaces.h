// Draws the scene's surfaces with a program built on shaders/geometry.vert: the loop the
// geometry pass and the forward passes share (they differ in the fragment shader and target),
// from any view: the camera's, or a light's frustum, a cube face (frame/view.h's
// cubeFaceView) or a cascade, whose view and projection the draw takes from `view`. With
// shaders/depth_only.frag it draws depths alone (alpha-masked surfaces alpha-tested).
#pragma once

#include "gl/program.h"
#include "passes/pass_state.h"
#include "passes/scene_resources.h"
#include "frame/view.h"

namespace gbr {

// Opaque: the G-buffer and forward-opaque passes (alpha-masked surfaces included);
// Transparent: the transparency pass.
enum class SurfaceSet { Opaque, Transparent };

// Sets per-draw uniforms (model-view composed in double, material, culling) and draws every
// draw of `set`. Returns the number of triangles submitted. `single_sided`: the culling of
// single-sided meshes (back faces for what the camera sees; none for a shadow map, where a
// surface blocks light from either side, SPEC 4.5).
std::size_t drawSurfaces(const SceneResources& scene, const ViewSetup& view,
                         const gl::Program& program, SurfaceSet set,
                         FaceCulling single_sided = FaceCulling::Back);

// One draw: its uniforms, culling and winding, then its triangles, from `indices` instead of
// the mesh's own index buffer when given (same count, e.g. sorted back to front). Expects
// `program` in use; call resetSurfaceState() after the last draw. Returns the triangles drawn.
std::size_t drawSurface(const SceneResources& scene, const ViewSetup& view,
                        const gl::Program& program, const SurfaceDraw& draw,
                        const gl::Buffer* indices = nullptr,
                        FaceCulling single_sided = FaceCulling::Back);
void resetSurfaceState();

}  // namespace gbr
