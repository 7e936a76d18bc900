// Internal to the glTF importer: the state shared by its files while one file is imported.
#pragma once

#include "scene/gltf_loader.h"
#include "util/printable.h"

#include <tiny_gltf.h>

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gbr::gltf {

struct Context {
    const tinygltf::Model& model;
    Scene& scene;
    const GltfImportOptions& options;
    std::string file;  // the path as the user gave it, first word of every message
    std::string name;  // the file name alone, for mesh and texture names

    // Caches so that shared glTF objects become shared gbr objects.
    std::map<int, int> materials;                  // glTF material -> Scene::materials
    std::map<std::pair<int, bool>, int> textures;  // (glTF texture, srgb) -> Scene::textures

    // "FILE: ELEMENT: problem", the one-line form of SPEC 1.
    // Problems may quote the file's strings (uris, extension names): printable() keeps each
    // message on one line.
    Error error(const std::string& element, const std::string& problem) const {
        return Error{ExitCode::BadInput, file + ": " + element + ": " + printable(problem)};
    }
    void warn(const std::string& element, const std::string& problem) const {
        scene.warnings.push_back(file + ": " + element + ": " + printable(problem));
    }
    void note(const std::string& problem) const { scene.notes.push_back(file + ": " + problem); }
};

// A double as a user would write it (0.5, 1e+30), not std::to_string's 0.500000.
inline std::string num(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

inline std::string indexed(const char* array, std::size_t index) {
    return std::string(array) + "[" + std::to_string(index) + "]";
}
inline std::string primitiveElement(int mesh, int primitive) {
    return indexed("meshes", static_cast<std::size_t>(mesh)) + "." +
           indexed("primitives", static_cast<std::size_t>(primitive));
}

}  // namespace gbr::gltf
