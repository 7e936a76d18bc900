#include "frame/gbuffer_layout.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace gbr {

namespace {

GBufferLayout makeFullLayout() {
    using P = AttachmentPresence;
    GBufferLayout l;
    l.kind = GBufferLayoutKind::Full;
    l.define = "GBR_GBUFFER_FULL";
    // Locations are fixed whatever is present (ids 3, emission 4), so a variant without ids
    // keeps the same outputs for the others. Units follow shaders/common/bindings.glsl's
    // reserved range for the G-buffer (0..2, 4, 7).
    l.attachments = {
        {"position", PixelFormat::RGBA32F, "shading-space xyz, w = roughness", P::Always, 0, 0},
        {"normal", PixelFormat::RGBA32F, "unit normal, w = material index", P::Always, 1, 1},
        {"albedo", PixelFormat::RGBA32F, "C_dif, a = metallic", P::Always, 2, 2},
        {"ids", PixelFormat::RG32UI, "object + 1, triangle + 1", P::WithIds, 3, -1},
        {"emission", PixelFormat::RGBA32F, "emission x emissive texture", P::WithEmission, 4, 7},
        {kDepthAttachment, PixelFormat::Depth32F, "reversed-Z depth", P::Always, -1, 4},
    };
    return l;
}

GBufferLayout makeCompactLayout() {
    using P = AttachmentPresence;
    GBufferLayout l;
    l.kind = GBufferLayoutKind::Compact;
    l.define = "GBR_GBUFFER_COMPACT";
    l.max_materials = 1u << 16;
    // Integer formats: the shader rounds each value itself (GL lets a unorm conversion take
    // either neighbour), so every implementation stores the same bits. Units as in full.
    l.attachments = {
        {"normal", PixelFormat::RGBA16UI,
         "octahedral normal (2 x 16 bits), material index, C_dif.b (16 bits) or with metallicRoughness textures "
         "roughness (16 bits)",
         P::Always, 0, 1},
        {"albedo", PixelFormat::RGBA8UI,
         "C_dif.rg sRGB-encoded (2 x 16 bits), or with metallicRoughness textures C_dif (3 x 8 bits) and metallic "
         "(8 bits)",
         P::Always, 1, 2},
        {"ids", PixelFormat::RG32UI, "object + 1, triangle + 1", P::WithIds, 2, -1},
        {"emission", PixelFormat::RGBA8UI, "emissive texel sRGB-encoded (times the material's emission)",
         P::WithEmission, 3, 7},
        {kDepthAttachment, PixelFormat::Depth32F, "reversed-Z depth; the position is reconstructed from it",
         P::Always, -1, 4},
    };
    return l;
}

std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    return s;
}

}  // namespace

const char* gbufferLayoutName(GBufferLayoutKind kind) {
    switch (kind) {
        case GBufferLayoutKind::Full: return "full";
        case GBufferLayoutKind::Compact: return "compact";
    }
    return "?";
}

const GBufferLayout& gbufferLayout(GBufferLayoutKind kind) {
    static const GBufferLayout kFull = makeFullLayout();
    static const GBufferLayout kCompact = makeCompactLayout();
    switch (kind) {
        case GBufferLayoutKind::Full: return kFull;
        case GBufferLayoutKind::Compact: return kCompact;
    }
    return kFull;
}

const std::vector<GBufferLayoutKind>& gbufferLayoutKinds() {
    static const std::vector<GBufferLayoutKind> kinds = {GBufferLayoutKind::Full, GBufferLayoutKind::Compact};
    return kinds;
}

std::vector<GBufferAttachment> GBufferLayout::present(bool with_ids, bool with_emission) const {
    std::vector<GBufferAttachment> out;
    for (const GBufferAttachment& a : attachments) {
        if (a.presence == AttachmentPresence::WithIds && !with_ids) continue;
        if (a.presence == AttachmentPresence::WithEmission && !with_emission) continue;
        out.push_back(a);
    }
    return out;
}

const GBufferAttachment& GBufferLayout::attachment(const std::string& name) const {
    for (const GBufferAttachment& a : attachments)
        if (a.name == name) return a;
    throw std::logic_error("G-buffer layout '" + define + "' has no attachment '" + name + "'");
}

bool GBufferLayout::has(const std::string& name) const {
    return std::any_of(attachments.begin(), attachments.end(),
                       [&](const GBufferAttachment& a) { return a.name == name; });
}

std::vector<std::string> GBufferLayout::defines() const {
    std::vector<std::string> out = {define};
    for (const GBufferAttachment& a : attachments) {
        const std::string prefix = "GBR_GBUFFER_" + upper(a.name);
        if (a.location >= 0) out.push_back(prefix + "_LOCATION " + std::to_string(a.location));
        if (a.unit >= 0) out.push_back(prefix + "_UNIT " + std::to_string(a.unit));
    }
    return out;
}

int bytesPerPixel(const std::vector<GBufferAttachment>& attachments) {
    int total = 0;
    for (const GBufferAttachment& a : attachments) total += pixelFormatBytes(a.format);
    return total;
}

}  // namespace gbr
