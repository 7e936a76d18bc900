// Loading scenes from files: gbr-scene/1 JSON (SPEC 2) and glTF (SPEC 3).
#pragma once

#include "scene/gltf_file_set.h"
#include "scene/scene.h"
#include "util/error.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace gbr {

struct LoadOptions {
    bool allow_energy_gain = false;  // --allow-energy-gain: skip the k_a + k_d + k_s <= 1 rule
};

// Dispatches on the extension: .json -> gbr-scene/1, .gltf/.glb -> glTF. Errors exit 2 and
// name the file, the JSON path or glTF element, and the problem.
Result<Scene> loadScene(const std::filesystem::path& path, const LoadOptions& options);

// Parses gbr-scene/1 text. `source_name` is used in messages; relative mesh and texture paths
// resolve against `base_dir`.
Result<Scene> parseSceneJson(std::string_view text, const std::string& source_name,
                             const std::filesystem::path& base_dir, const LoadOptions& options);

// A .gltf/.glb held in memory as a scene of its own (what loadScene does for such a file):
// `name` is used in messages, external buffers and images come from `files`.
Result<Scene> loadGltfSceneFromMemory(std::string_view bytes, const std::string& name,
                                      const gltf::FileSet& files);

// The built-in showcase scene (scenes/showcase.json compiled into the binary).
Scene builtinShowcaseScene();

}  // namespace gbr
