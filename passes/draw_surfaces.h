// Draws the scene's surfaces with a program built on shaders/geometry.vert: the loop the
// geometry pass and the forward passes share (they differ in the fragment shader and target).
#pragma once

#include "gl/program.h"
#include "passes/scene_resources.h"
#include "render/view.h"

namespace gbr {

// All: transparent surfaces drawn as opaque, while no transparency pass exists.
enum class SurfaceSet { Opaque, Transparent, All };

// Sets per-draw uniforms (model-view composed in double, material, culling) and draws every
// draw of `set`. Returns the number of triangles submitted.
std::size_t drawSurfaces(const SceneResources& scene, const ViewSetup& view,
                         const gl::Program& program, SurfaceSet set);

}  // namespace gbr
