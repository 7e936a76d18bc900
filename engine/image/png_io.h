// PNG through stb (internal: the public entry points are writePng and readImage).
#pragma once

#include "image/image.h"

#include <string>
#include <string_view>

namespace gbr::image_detail {

// Decodes a PNG held in memory; `name` starts every message.
Result<ImageRGBA> decodePng(std::string_view bytes, const std::string& name);

}  // namespace gbr::image_detail
