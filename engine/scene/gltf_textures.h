// glTF textures, images and samplers -> gbr::Texture, and KHR_texture_transform.
#pragma once

#include "scene/gltf_context.h"

#include <glm/glm.hpp>

namespace gbr::gltf {

// What a material's texture slot says: tinygltf keeps TextureInfo, NormalTextureInfo and
// OcclusionTextureInfo as unrelated types, so the slot is reduced to this first.
struct TextureSlot {
    int index = -1;
    int texcoord = 0;
    const tinygltf::ExtensionMap* extensions = nullptr;
};

template <class Info>
TextureSlot slotOf(const Info& info) {
    return TextureSlot{info.index, info.texCoord, &info.extensions};
}

// The texture of `slot` decoded (once per texture and colour space) into Scene::textures, with
// its sampler and UV transform. `where` names the slot, e.g.
// "materials[2].pbrMetallicRoughness.baseColorTexture". A missing or undecodable image is an
// error.
Result<TextureRef> importTexture(Context& ctx, const TextureSlot& slot, bool srgb,
                                 const std::string& where);

// Means of a metallicRoughness texture in [0,1]: x = metallic (blue channel), y = roughness
// (green channel); the per-material approximation documented in docs/gltf.md.
Result<glm::dvec2> meanMetallicRoughness(Context& ctx, const TextureSlot& slot,
                                         const std::string& where);

// Mean linear RGB of a decoded texture (sRGB decoded first when Texture::srgb).
glm::dvec3 meanLinearColor(const Texture& texture);

}  // namespace gbr::gltf
