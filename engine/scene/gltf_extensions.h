// The glTF extensions gbr reads, and the check of what a file requires, made on its JSON before
// tinygltf parses it (SPEC 3: unsupported required extensions are named). tinygltf 2.7 has no
// Draco decoder: a compressed primitive's accessors have no bufferView, and tinygltf stops at
// "accessor[0] invalid bufferView", which names neither the extension nor the cause.
#pragma once

#include "util/error.h"

#include <nlohmann/json.hpp>

#include <set>
#include <string>

namespace gbr::gltf {

const std::set<std::string>& supportedExtensions();

// BadInput "FILE: extensionsRequired: unsupported extension X, Y (...)" when the file requires
// an extension gbr does not read; "FILE: meshes[i].primitives[j]: ..." when a primitive is
// Draco-compressed without an uncompressed fallback even though the file does not require
// Draco (then nothing of it could render). `doc` is the file's JSON, of any shape.
Result<void> checkRequiredExtensions(const std::string& file, const nlohmann::json& doc);

}  // namespace gbr::gltf
