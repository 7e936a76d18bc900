// Checks shared by the readers and writers of this module (internal, not part of the API).
#pragma once

#include "util/error.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace gbr::image_detail {

// "PATH: image size WxH is outside 1..16384" when a side is out of range, BadInput.
Result<void> checkImageSize(const std::filesystem::path& path, std::int64_t width,
                            std::int64_t height);

// "PATH: cannot open: REASON" (BadInput) unless `path` is a regular file we may read.
Result<void> checkReadableFile(const std::filesystem::path& path);

std::string sizeText(std::int64_t width, std::int64_t height);

}  // namespace gbr::image_detail
