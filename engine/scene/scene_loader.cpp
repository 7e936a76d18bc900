// Loading a scene file by its extension, and the built-in showcase scene.
#include "scene/scene_loader.h"

#include "util/file_read.h"
#include "scene/gltf_loader.h"
#include "util/resources.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace gbr {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension;
}

}  // namespace

Result<Scene> loadScene(const std::filesystem::path& path, const LoadOptions& options) {
    const std::string name = path.string();
    const std::string extension = lowerExtension(path);
    std::error_code ec;
    if (extension == ".json") {
        if (!std::filesystem::exists(path, ec)) return badInput(name + ": scene file not found");
        auto text = readFileCapped(path, kMaxSceneFileBytes);
        if (!text) return std::unexpected(std::move(text.error()));
        return parseSceneJson(*text, name, path.parent_path(), options);
    }
    if (extension == ".gltf" || extension == ".glb") {
        if (!std::filesystem::exists(path, ec)) return badInput(name + ": glTF file not found");
        auto bytes = readFileCapped(path, gltf::kMaxGltfFileBytes);
        if (!bytes) return std::unexpected(std::move(bytes.error()));
        return loadGltfSceneFromMemory(*bytes, name, gltf::FolderFileSet(path.parent_path()));
    }
    return badInput(name + ": unknown scene file type '" + extension +
                    "' (expected .json, .gltf or .glb)");
}

Result<Scene> loadGltfSceneFromMemory(std::string_view bytes, const std::string& name,
                                      const gltf::FileSet& files) {
    Scene scene;
    scene.source = name;
    scene.materials.push_back(defaultMaterial());
    GltfImportOptions gltf;
    gltf.as_scene = true;
    if (auto imported = appendGltfFromMemory(scene, bytes, name, files, gltf); !imported)
        return std::unexpected(std::move(imported.error()));
    return scene;
}

Scene builtinShowcaseScene() {
    constexpr const char* kSource = "built-in showcase scene";
    const auto text = findResource("scenes/showcase.json");
    if (!text) {
        std::fprintf(stderr, "gbr: scene loader: %s is missing from the binary\n", kSource);
        std::abort();
    }
    auto scene = parseSceneJson(*text, kSource, {}, LoadOptions{});
    if (!scene) {
        // The file is compiled in and covered by tests, so this is a build defect.
        std::fprintf(stderr, "gbr: scene loader: %s does not load: %s\n", kSource,
                     scene.error().message.c_str());
        std::abort();
    }
    return std::move(*scene);
}

}  // namespace gbr
