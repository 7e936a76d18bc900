// KHR_lights_punctual -> gbr::Light (files without lights get scene/default_rig.h).
#pragma once

#include "scene/gltf_context.h"

namespace gbr::gltf {

// The light a node carries (node.extensions.KHR_lights_punctual.light), placed by the node's
// world transform (position = origin, direction = local -Z).
Result<void> importLight(Context& ctx, const tinygltf::Value& node_extension,
                         const glm::dmat4& world, const std::string& node);

}  // namespace gbr::gltf
