// glTF metallic-roughness materials -> gbr's Phong materials (docs/gltf.md has the formulas).
#pragma once

#include "scene/gltf_context.h"
#include "scene/metallic_roughness.h"

#include <glm/glm.hpp>

#include <optional>

namespace gbr::gltf {

// The rule itself lives in scene/metallic_roughness.h (the reference applies it per pixel).
using gbr::PhongTerms;
using gbr::phongFromMetallicRoughness;

// The Scene::materials index of glTF material `index`, imported on first use with its
// textures. -1 (a primitive without material) maps to materials[0], the scene's default.
Result<int> importMaterial(Context& ctx, int index);

// The UV set of glTF material `index`'s normal map, or nullopt without one: the primitive code
// computes tangents from it when the file gives none.
std::optional<int> normalMapTexcoord(const Context& ctx, int index);

}  // namespace gbr::gltf
