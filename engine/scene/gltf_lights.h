// KHR_lights_punctual -> gbr::Light, and the default lighting of files without lights.
#pragma once

#include "scene/gltf_context.h"

namespace gbr::gltf {

// The light a node carries (node.extensions.KHR_lights_punctual.light), placed by the node's
// world transform (position = origin, direction = local -Z).
Result<void> importLight(Context& ctx, const tinygltf::Value& node_extension,
                         const glm::dmat4& world, const std::string& node);

// One directional light from above-left-behind the current camera plus an ambient term, for a
// file without lights; recorded in Scene::notes.
void addDefaultLighting(Context& ctx);

inline constexpr double kDefaultAmbient = 1.0;  // times each glTF material's k_ambient 0.1

}  // namespace gbr::gltf
