// One glTF mesh primitive -> one gbr::Mesh (triangle list, unit normals, validated indices).
#pragma once

#include "scene/gltf_context.h"

#include <optional>

namespace gbr::gltf {

// Builds meshes[mesh].primitives[primitive]. Triangles, strips and fans become triangle lists;
// points and lines give nullopt (the caller names them in one warning). Missing normals are
// computed flat (vertices unwelded); missing tangents are computed when `normal_map_uv` is
// set. `material` is the Scene::materials index to store.
Result<std::optional<Mesh>> buildPrimitive(const Context& ctx, int mesh, int primitive,
                                           int material, std::optional<int> normal_map_uv);

}  // namespace gbr::gltf
