// glTF 2.0 (.gltf, .glb) import through tinygltf (SPEC 3).
#pragma once

#include "scene/gltf_file_set.h"
#include "scene/scene.h"
#include "util/error.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace gbr {

struct GltfImportOptions {
    // Placement of the glTF's default scene inside the gbr scene.
    glm::dmat4 parent_transform{1.0};
    // Value written to Instance::object for everything imported; -1 = one object per glTF node
    // (numbered after the instances already in the scene).
    int object = -1;
    // A scene-file `material` replacing the file's own materials; -1 = keep them.
    int material_override = -1;
    // True when the glTF is the whole scene (`gbr render model.glb`): also import the first
    // camera, KHR_lights_punctual lights, and the default light + ambient if it has none,
    // and frame the bounds when it has no camera.
    bool as_scene = false;
};

// Appends the file's meshes, materials, textures and instances to `scene` (and, with
// `as_scene`, its camera and lights). Errors name the file and the glTF element, exit 2.
Result<void> appendGltf(Scene& scene, const std::filesystem::path& file,
                        const GltfImportOptions& options);

// The same for a .gltf/.glb held in `bytes`: `name` is the file name used in messages (its
// extension .glb requires GLB content), and external buffers and images come from `files`.
// On error `scene` is left as it was.
Result<void> appendGltfFromMemory(Scene& scene, std::string_view bytes, const std::string& name,
                                  const gltf::FileSet& files, const GltfImportOptions& options);

}  // namespace gbr
