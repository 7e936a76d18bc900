// Shader variants as typed flags (GUIDE rule 5): what a scene needs becomes a #define prelude,
// so code a scene does not use is compiled out instead of branched over.
#pragma once

#include <string>
#include <vector>

namespace gbr {

struct ShaderFeatures {
    bool directional = false;  // GBR_HAS_DIRECTIONAL: the scene has directional lights
    bool point = false;        // GBR_HAS_POINT
    bool spot = false;         // GBR_HAS_SPOT
    bool specular = false;     // GBR_HAS_SPECULAR: some material has k_specular > 0
    bool toon = false;         // GBR_HAS_TOON: some material uses the toon model
    bool textures = false;     // GBR_HAS_TEXTURES: some material samples a base texture
    bool normal_maps = false;  // GBR_HAS_NORMAL_MAP: some material has a normal texture
    bool emissive_textures = false;  // GBR_HAS_EMISSIVE_TEXTURE: per-pixel emission (G-buffer layer)
    bool write_ids = false;    // GBR_WRITE_IDS: the geometry pass writes object/primitive ids
    bool write_terms = false;  // GBR_WRITE_TERMS: lighting also writes its four terms (dumps)

    std::vector<std::string> defines() const;
    std::string describe() const;  // "directional point specular", for --explain
    bool operator==(const ShaderFeatures&) const = default;
};

// Every combination of features the renderer can request, for offline validation.
std::vector<ShaderFeatures> allShaderFeatureCombinations();

}  // namespace gbr
