// The tonemap operators of SPEC 6, named by the scene file's "tonemap" and applied by
// image/tonemap.h. Apart from the operators so that scene.h can name it; the image module needs
// nothing of the scene's.
#pragma once

namespace gbr {

enum class Tonemap { Clamp, Reinhard, Aces };

}  // namespace gbr
