// Shader variants as typed values (GUIDE rule 5): what a scene needs becomes a #define
// prelude, so code a scene does not use is compiled out instead of branched over. Flags
// become `#define NAME`; enumerated values (the G-buffer layout, a tile size) become
// `#define NAME VALUE` or select one of several defines.
#pragma once

#include "frame/gbuffer_layout.h"
#include "util/light_kinds.h"

#include <cstddef>
#include <string>
#include <vector>

namespace gbr {

// The flags, listed once: X(member, define, name) gives each a bool member of ShaderFeatures,
// its #define and its name in --explain and --stats. A new row is a new flag everywhere: the
// prelude, describe(), the representative set, and every test that walks kShaderFeatureFlags.
//   GBR_LONG_LIGHT_LOOPS: a pixel may loop over more than kPlainLightLoopLimit lights, which the
//   plain loop form would take past llvmpipe's 65535 loop iterations per shader invocation
//   (shaders/common/shading.glsl, addReachingLights).
#define GBR_SHADER_FEATURE_FLAGS(X)                                                                           \
    X(directional, "GBR_HAS_DIRECTIONAL", "directional") /* the scene has directional lights */           \
    X(point, "GBR_HAS_POINT", "point")                                                                     \
    X(spot, "GBR_HAS_SPOT", "spot")                                                                        \
    X(specular, "GBR_HAS_SPECULAR", "specular")    /* some material has k_specular > 0 */                   \
    X(toon, "GBR_HAS_TOON", "toon")                /* some material uses the toon model */                  \
    X(textures, "GBR_HAS_TEXTURES", "textures")    /* some material samples a base texture */               \
    X(normal_maps, "GBR_HAS_NORMAL_MAP", "normal-maps") /* some material has a normal texture */            \
    X(emissive_textures, "GBR_HAS_EMISSIVE_TEXTURE", "emissive-textures") /* per-pixel emission */          \
    /* some material samples a glTF metallicRoughness texture; its Phong terms are derived per */          \
    /* pixel from the G-buffer's metallic and roughness */                                                 \
    X(metallic_roughness_textures, "GBR_HAS_METALLIC_ROUGHNESS_TEXTURE", "metallic-roughness-textures")    \
    X(write_ids, "GBR_WRITE_IDS", "ids")       /* the geometry pass writes object/primitive ids */          \
    X(write_terms, "GBR_WRITE_TERMS", "terms") /* lighting also writes its four terms (dumps) */            \
    X(long_light_loops, "GBR_LONG_LIGHT_LOOPS", "long-light-loops")                                    \
    X(shadows, "GBR_HAS_SHADOWS", "shadows") /* some light of the frame has a shadow map (SPEC 4.5) */  \
    /* with shadows, some light casts none: each kind's casting lights get loops of their own, */       \
    /* and the other lights' loops have no lookup (shaders/common/shading.glsl) */                     \
    X(unshadowed, "GBR_HAS_UNSHADOWED", "unshadowed")                                                    \
    /* the lighting pass writes the finished 8-bit display image itself (passes/lighting_pass.h) */        \
    X(encode_display, "GBR_ENCODE_DISPLAY", "encode-display")

struct ShaderFeatures {
#define GBR_SHADER_FEATURE_MEMBER(member, define, name) bool member = false;
    GBR_SHADER_FEATURE_FLAGS(GBR_SHADER_FEATURE_MEMBER)
#undef GBR_SHADER_FEATURE_MEMBER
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

// One flag of GBR_SHADER_FEATURE_FLAGS, for code that walks them all.
struct ShaderFeatureFlag {
    bool ShaderFeatures::*member;
    const char* define;
    const char* name;
};
inline constexpr ShaderFeatureFlag kShaderFeatureFlags[] = {
#define GBR_SHADER_FEATURE_ROW(member, define, name) {&ShaderFeatures::member, define, name},
    GBR_SHADER_FEATURE_FLAGS(GBR_SHADER_FEATURE_ROW)
#undef GBR_SHADER_FEATURE_ROW
};

// The flag that compiles in the lights of a kind: the flag named as the kind (kLightKinds'
// name); a kind without one is a programmer error (std::logic_error, caught by tests).
bool ShaderFeatures::*lightKindFlag(LightType type);

// The most lights one pixel's loops may cover in the plain form: N / 32 + 2 N iterations,
// below llvmpipe's 65535 with room for the directional loop.
inline constexpr std::size_t kPlainLightLoopLimit = 32000;

// A representative set of variants for offline validation: none, all, each flag alone, all
// but each flag, each under every enumerated value. Covers every #ifdef branch on its own
// and in combination with everything else, without compiling all 2^N combinations.
std::vector<ShaderFeatures> representativeShaderFeatures();

}  // namespace gbr
