// Reading a .gltf/.glb file into a tinygltf::Model, with our own checks in front of tinygltf's
// (GLB header, JSON syntax, file size caps, image bytes kept encoded for later decoding).
#pragma once

#include "util/error.h"

#include <tiny_gltf.h>

#include <filesystem>
#include <string>
#include <vector>

namespace gbr::gltf {

// Largest .glb/.gltf/.bin/image file read (the GLB format itself stops at 4 GiB).
inline constexpr std::size_t kMaxGltfFileBytes = std::size_t(2) << 30;

// Parses `file` (format chosen by content: GLB magic, else JSON). tinygltf's warnings are
// appended to `warnings` as "FILE: glTF: ..."; its errors become one BadInput line.
// Images are not decoded here: Image::image holds the encoded bytes (empty when an external
// image file was missing) and Image::as_is is true.
Result<void> readModel(const std::filesystem::path& file, tinygltf::Model& model,
                       std::vector<std::string>& warnings);

}  // namespace gbr::gltf
