// Parsing a .gltf/.glb held in memory into a tinygltf::Model, with our own checks in front of
// tinygltf's (GLB header, JSON syntax, file size caps, image bytes kept encoded for later decoding).
#pragma once

#include "scene/gltf_file_set.h"
#include "util/error.h"

#include <tiny_gltf.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace gbr::gltf {

// Parses the glTF held in `bytes` (format chosen by content: GLB magic, else JSON; a `name`
// ending in .glb must be GLB). `name` starts every message; external buffers and images come
// from `files`. tinygltf's warnings are appended to `warnings` as "NAME: glTF: ..."; its errors
// become one BadInput line. Images are not decoded here: Image::image holds the encoded bytes
// (empty when an external image file was missing) and Image::as_is is true.
Result<void> readModel(std::string_view bytes, const std::string& name,
                       const FileSet& files, tinygltf::Model& model,
                       std::vector<std::string>& warnings);

}  // namespace gbr::gltf
