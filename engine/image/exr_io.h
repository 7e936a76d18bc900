// EXR reading (internal: the public entry points are readImage and readExrChannels).
#pragma once

#include "image/image.h"

namespace gbr::image_detail {

Result<ImageRGBA> readExrRGBA(const std::filesystem::path& path);

}  // namespace gbr::image_detail
