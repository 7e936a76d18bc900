// Private to the gbr-scene/1 parser: one reader per top-level section of SPEC 2. Each one
// validates its section completely and writes into the Scene only what it accepted.
#pragma once

#include "scene/scene.h"
#include "scene/scene_json_reader.h"
#include "scene/scene_loader.h"

#include <filesystem>
#include <map>
#include <string>

namespace gbr::scene_json {

// What the sections share while one file is parsed.
struct ParseContext {
    const std::string& file;               // name used in messages
    const std::filesystem::path& base_dir; // relative mesh and texture paths start here
    const LoadOptions& options;
};

// Scene-file material name -> index into Scene::materials ("default" -> 0).
using MaterialIndex = std::map<std::string, int, std::less<>>;

Result<void> readImage(const Node& node, ImageSettings& image);
Result<void> readCamera(const Node& node, Camera& camera);
// `animation`: sets Scene::light_orbits when it holds `light_orbits`.
Result<void> readAnimation(const Node& node, Scene& scene);
// The sections with many elements record each element's problem in `problems` and go on with
// the next. A material that failed is still indexed (as the default material), so objects
// naming it do not add an "unknown material" of their own.
MaterialIndex readMaterials(const Node& node, const ParseContext& context, Scene& scene,
                            ProblemList& problems);
void readLights(const Node& node, Scene& scene, ProblemList& problems);
void readObjects(const Node& node, const ParseContext& context, const MaterialIndex& materials,
                 Scene& scene, ProblemList& problems);

}  // namespace gbr::scene_json
