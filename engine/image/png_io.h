// PNG through stb (internal: the public entry points are writePng and readImage).
#pragma once

#include "image/image.h"

namespace gbr::image_detail {

Result<ImageRGBA> readPng(const std::filesystem::path& path);

}  // namespace gbr::image_detail
