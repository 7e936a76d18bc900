// Reading whole input files with a size cap, so a huge or endless input (a 50 GiB file,
// /dev/zero) is refused instead of allocated (SPEC 11: inputs are untrusted).
#pragma once

#include "util/error.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace gbr {

inline constexpr std::size_t kMaxSceneFileBytes = std::size_t(256) << 20;    // JSON
inline constexpr std::size_t kMaxTextureFileBytes = std::size_t(1024) << 20;  // PNG/JPEG
// PNG read by `gbr diff` (stb decodes from memory with an int length, so below 2 GiB).
inline constexpr std::size_t kMaxPngFileBytes = (std::size_t(2) << 30) - 1;

// The file's bytes, or a BadInput error "PATH: problem" when it cannot be opened, is not a
// regular file, or is larger than `max_bytes`.
Result<std::string> readFileCapped(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace gbr
