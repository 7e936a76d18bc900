// The G-buffer layout as data (SPEC 5): one description per layout, from which follow the
// geometry pass's outputs (locations), the textures the lighting, outline and decode passes
// sample (units), the graph's resource descriptors, --explain's table and the shader
// prelude. The encode and decode themselves live in one GLSL file, shaders/common/gbuffer.glsl,
// selected by the layout's define; every shader that touches the G-buffer includes it.
//
// `full` (the accuracy baseline, 32-bit floats throughout), 52 bytes per pixel:
//   position  RGBA32F  shading-space xyz (frame/view.h), w = roughness
//   normal    RGBA32F  unit normal (view axes), w = material index
//   albedo    RGBA32F  C_dif, a = metallic
//   ids       RG32UI   object + 1, triangle + 1 (only when something reads them: dumps)
//   emission  RGBA32F  emission x emissive texture (only when a material has one)
//   depth     DEPTH32F reversed-Z; 0 = no geometry (both layouts)
// `compact` (SPEC 5: at most 16 bytes per pixel with depth), 16 bytes per pixel:
//   normal    RGBA16UI octahedral normal (2 x 16 bits), material index, C_dif.b (16 bits)
//   albedo    RGBA8UI  C_dif.r and .g, 16 bits each as byte pairs; C_dif sRGB-encoded
//   with a metallicRoughness texture in the scene (GBR_HAS_METALLIC_ROUGHNESS_TEXTURE):
//   normal    RGBA16UI octahedral normal, material index, roughness (16 bits)
//   albedo    RGBA8UI  C_dif sRGB-encoded (3 x 8 bits), metallic (8 bits)
//   ids       RG32UI   as above (dumps only)
//   emission  RGBA8UI  the emissive texel, sRGB-encoded (only with emissive textures: 20 bytes)
//   depth     DEPTH32F reversed-Z: the position is reconstructed from it
// metallic and roughness matter only to materials with a glTF metallicRoughness texture.
#pragma once

#include "util/pixel_format.h"

#include <cstddef>
#include <string>
#include <vector>

namespace gbr {

enum class GBufferLayoutKind { Full, Compact };

// The G-buffer depth's attachment and resource name, shared with forward's own depth so that
// the transparency pass reads "depth" whatever the strategy.
inline constexpr const char* kDepthAttachment = "depth";

const char* gbufferLayoutName(GBufferLayoutKind kind);

// What decides whether an attachment exists in a given frame.
enum class AttachmentPresence {
    Always,
    WithIds,       // something reads object/primitive ids (dumps, coverage comparisons)
    WithEmission,  // some material has an emissive texture: per-pixel emission
};

struct GBufferAttachment {
    std::string name;   // "position": graph resource "gbuffer.position", GLSL GBR_GBUFFER_POSITION_*
    PixelFormat format;
    std::string holds;  // what the channels mean, for --explain and docs
    AttachmentPresence presence = AttachmentPresence::Always;
    int location = -1;  // fragment output of the geometry pass (-1 for depth)
    int unit = -1;      // texture unit the reading passes sample it from

    std::string resource() const { return name == kDepthAttachment ? name : "gbuffer." + name; }
};

struct GBufferLayout {
    GBufferLayoutKind kind = GBufferLayoutKind::Full;
    std::string define;  // GBR_GBUFFER_FULL: selects the encode/decode of gbuffer.glsl
    std::vector<GBufferAttachment> attachments;  // colour attachments, then depth last
    // Material indices the layout can store (0: any std::uint32_t): compact keeps 16 bits.
    std::size_t max_materials = 0;

    // The attachments present in a frame with or without ids and per-pixel emission.
    std::vector<GBufferAttachment> present(bool with_ids, bool with_emission) const;
    const GBufferAttachment& attachment(const std::string& name) const;  // throws when absent
    bool has(const std::string& name) const;
    // #defines for the shader prelude: the layout's define, and per attachment
    // GBR_GBUFFER_<NAME>_LOCATION / _UNIT.
    std::vector<std::string> defines() const;
};

const GBufferLayout& gbufferLayout(GBufferLayoutKind kind);
// Every layout, in the order --gbuffer lists them.
const std::vector<GBufferLayoutKind>& gbufferLayoutKinds();

int bytesPerPixel(const std::vector<GBufferAttachment>& attachments);

}  // namespace gbr
