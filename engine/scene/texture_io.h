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

// Checks what decoding needs from the header alone (PNG or JPEG by signature, a header stb_image
// reads, sides within kMaxImageSide), without decoding the pixels: the glTF loader checks every
// image this way before it decodes any (docs/gltf.md). The errors are decodeTextureMemory's.
Result<void> checkTextureHeader(const unsigned char* data, std::size_t size, const std::string& name);

// Decodes an image held in memory (a glTF buffer view, a data: URI); `name` is used in
// messages and becomes Texture::name. Only PNG and JPEG are accepted (by signature).
Result<Texture> decodeTextureMemory(const unsigned char* data, std::size_t size, std::string name,
                                    bool srgb);

}  // namespace gbr
