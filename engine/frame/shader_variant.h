// Shader variants as typed values (GUIDE rule 5): what a scene needs becomes a #define
// prelude, so code a scene does not use is compiled out instead of branched over. Flags
// become `#define NAME`; enumerated values (the G-buffer layout, a tile size) become
// `#define NAME VALUE` or select one of several defines.
#pragma once

#include "frame/gbuffer_layout.h"

#include <cstddef>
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
    // GBR_HAS_METALLIC_ROUGHNESS_TEXTURE: some material samples a glTF metallicRoughness
    // texture; its Phong terms are derived per pixel from the G-buffer's metallic, roughness
    bool metallic_roughness_textures = false;
    bool write_ids = false;    // GBR_WRITE_IDS: the geometry pass writes object/primitive ids
    bool write_terms = false;  // GBR_WRITE_TERMS: lighting also writes its four terms (dumps)
    // GBR_LONG_LIGHT_LOOPS: a pixel may loop over more than kPlainLightLoopLimit lights, which
    // the plain loop form would take past llvmpipe's 65535 loop iterations per shader
    // invocation (shaders/common/shading.glsl, addReachingLights).
    bool long_light_loops = false;
    // Enumerated values.
    GBufferLayoutKind gbuffer = GBufferLayoutKind::Full;  // the layout's defines (gbuffer_layout.h)
    unsigned tile_size = 0;    // GBR_TILE_SIZE N for tiled/clustered shaders; 0 = none
    unsigned light_lists = 0;  // GBR_LIGHT_LISTS: 0 every light, 1 per-tile lists, 2 per-cluster

    // The flags only (GBR_HAS_*, GBR_WRITE_*), as --stats lists them.
    std::vector<std::string> defines() const;
    // Everything the shader prelude needs: the flags, then the enumerated values.
    std::vector<std::string> preludeDefines() const;
    std::string describe() const;  // "directional point specular", for --explain and cache keys
    bool operator==(const ShaderFeatures&) const = default;
};

// The most lights one pixel's loops may cover in the plain form: N / 32 + 2 N iterations,
// below llvmpipe's 65535 with room for the directional loop.
inline constexpr std::size_t kPlainLightLoopLimit = 32000;

// A representative set of variants for offline validation: none, all, each flag alone, all
// but each flag, each under every enumerated value. Covers every #ifdef branch on its own
// and in combination with everything else, without compiling all 2^N combinations.
std::vector<ShaderFeatures> representativeShaderFeatures();

}  // namespace gbr
