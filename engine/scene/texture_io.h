// Decoding PNG/JPEG images (stb_image) into gbr::Texture, 8-bit RGBA, rows top to bottom.
#pragma once

#include "scene/scene.h"
#include "util/error.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace gbr {

// Reads and decodes an image file; `srgb` marks colour data. Errors (BadInput) name the
// file: missing, too large, undecodable, or a side above kMaxImageSide.
Result<Texture> loadTextureFile(const std::filesystem::path& path, bool srgb);

// Decodes an image held in memory (a glTF buffer view, a data: URI); `name` is used in
// messages and becomes Texture::name. Only PNG and JPEG are accepted (by signature).
Result<Texture> decodeTextureMemory(const unsigned char* data, std::size_t size, std::string name,
                                    bool srgb);

}  // namespace gbr
