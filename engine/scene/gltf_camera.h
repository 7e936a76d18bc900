// glTF cameras, and the framing camera for files without one (as_scene only).
#pragma once

#include "scene/gltf_context.h"

namespace gbr::gltf {

// Sets Scene::camera from cameras[camera] placed by a node's world transform (a glTF camera
// looks down its local -Z with +Y up). A given aspect ratio sets the image width (height kept).
Result<void> importCamera(Context& ctx, int camera, const glm::dmat4& world,
                          const std::string& node);

// Points a 45 degree perspective camera along -Z at the box [lo, hi], far enough back that its
// bounding sphere fits the vertical field of view.
void frameBounds(Scene& scene, const glm::dvec3& lo, const glm::dvec3& hi);

}  // namespace gbr::gltf
