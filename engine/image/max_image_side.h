// The largest image side of SPEC 11, which the image readers and writers refuse beyond and
// the scene loaders, the renderers and the commands check against (scene/scene.h has the
// other limits of SPEC 11).
#pragma once

namespace gbr {

inline constexpr int kMaxImageSide = 16384;

}  // namespace gbr
