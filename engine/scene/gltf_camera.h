// glTF cameras (as_scene only); files without one get the framing camera (scene/framing.h).
#pragma once

#include "scene/gltf_context.h"

namespace gbr::gltf {

// cameras[camera] placed by a node's world transform (a glTF camera looks down its local -Z
// with +Y up), named by the camera or else by the node.
Result<SceneCamera> importCamera(const Context& ctx, int camera, const glm::dmat4& world,
                                 int node);

// Sets the image width from the camera's aspect ratio (height kept), with a note.
void applyCameraAspect(Context& ctx, const SceneCamera& camera);

}  // namespace gbr::gltf
