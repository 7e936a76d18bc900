// The G-buffer layout as data (SPEC 5): one description per layout, from which follow the
// geometry pass's outputs (locations), the textures the lighting, outline and decode passes
// sample (units), the graph's resource descriptors, --explain's table and the shader
// prelude. The encode and decode themselves live in one GLSL file, shaders/common/gbuffer.glsl,
// selected by the layout's define; every shader that touches the G-buffer includes it.
//
// `full` (the accuracy baseline, 32-bit floats throughout):
//   position  RGBA32F  view-space xyz, w = 1 on surfaces (0 = no geometry)
//   normal    RGBA32F  unit view-space normal, w = material index
//   albedo    RGBA32F  C_dif
//   ids       RG32UI   object + 1, triangle + 1 (only when something reads them: dumps)
//   emission  RGBA32F  emission x emissive texture (only when a material has one)
//   depth     DEPTH32F reversed-Z
#pragma once

#include "util/pixel_format.h"

#include <string>
#include <vector>

namespace gbr {

enum class GBufferLayoutKind { Full };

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

    // The attachments present in a frame with or without ids and per-pixel emission.
    std::vector<GBufferAttachment> present(bool with_ids, bool with_emission) const;
    const GBufferAttachment& attachment(const std::string& name) const;  // throws when absent
    bool has(const std::string& name) const;
    // #defines for the shader prelude: the layout's define, and per attachment
    // GBR_GBUFFER_<NAME>_LOCATION / _UNIT.
    std::vector<std::string> defines() const;
};

const GBufferLayout& gbufferLayout(GBufferLayoutKind kind);

int bytesPerPixel(const std::vector<GBufferAttachment>& attachments);

}  // namespace gbr
