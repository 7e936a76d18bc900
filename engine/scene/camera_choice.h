// `--camera NAME|INDEX|auto` (SPEC 3): which camera renders a loaded scene. Applied once the
// image has its final size, because the framing camera fits the model to the image's aspect.
#pragma once

#include "scene/scene.h"
#include "util/error.h"

#include <string>

namespace gbr {

// `choice`:
//   ""      the file's own choice: its first camera, else the framing camera, fitted again to
//           the final image size
//   "auto"  the framing camera (scene/framing.h), also for a scene file
//   INDEX   the glTF file's cameras[INDEX] (digits only); a scene file's camera is 0
//   NAME    the glTF camera of that name, else the camera of the node of that name
// A chosen file camera with an aspect ratio sets the image width unless `keep_size` (--size
// was given). The default rig (Scene::default_lights) is aimed again from the chosen camera.
// An unknown choice is BadInput naming it and listing the cameras there are.
// A glTF camera (the file's default or one chosen) that crops the model (scene/framing.h's
// modelInFrame: a vertex projects outside the image or past near/far) adds one warning that
// suggests --camera auto, unless the eye lies inside the model's bounds (an interior view).
Result<void> chooseCamera(Scene& scene, const std::string& choice, bool keep_size);

// "cameras[1] 'close-up'": how messages and `gbr info` name a file's camera.
std::string describeCamera(const SceneCamera& camera);

}  // namespace gbr
