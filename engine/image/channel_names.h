// Channel names of the single-channel layers of SPEC 7 (all but Z): LAYER.X, the form in
// which Blender's compositor lists a layer (a bare `object` channel is not shown; measured
// with Blender 3.4, docs/gbuffer-dump.md), and which oiiotool and Nuke read as the layer it
// names. `--layers` takes the layer name (`object`), the file holds `object.X`.
#pragma once

#include <string>
#include <string_view>

namespace gbr {

inline std::string singleChannelName(std::string_view layer) { return std::string(layer) + ".X"; }

inline constexpr const char* kMaterialChannel = "material.X";
inline constexpr const char* kObjectChannel = "object.X";
inline constexpr const char* kPrimitiveChannel = "primitive.X";
inline constexpr const char* kLightsChannel = "lights.X";
inline constexpr const char* kShadowedChannel = "shadowed.X";

}  // namespace gbr
