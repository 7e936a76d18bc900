#include "passes/gbuffer.h"

namespace gbr {

namespace {
constexpr GLenum kPositionFormat = GL_RGBA32F;
constexpr GLenum kNormalFormat = GL_RGBA32F;
constexpr GLenum kAlbedoFormat = GL_RGBA32F;
constexpr GLenum kIdsFormat = GL_RG32UI;
constexpr GLenum kEmissionFormat = GL_RGBA32F;
constexpr GLenum kDepthFormat = GL_DEPTH_COMPONENT32F;

AttachmentInfo describe(const char* name, GLenum format) {
    return {name, gl::formatName(format), gl::bytesPerPixel(format)};
}
}  // namespace

std::vector<AttachmentInfo> fullLayoutAttachments(bool with_ids, bool with_emission) {
    std::vector<AttachmentInfo> out = {describe("position", kPositionFormat),
                                       describe("normal+material", kNormalFormat),
                                       describe("albedo", kAlbedoFormat)};
    if (with_ids) out.push_back(describe("ids", kIdsFormat));
    if (with_emission) out.push_back(describe("emission", kEmissionFormat));
    out.push_back(describe("depth", kDepthFormat));
    return out;
}

int totalBytesPerPixel(const std::vector<AttachmentInfo>& attachments) {
    int total = 0;
    for (const AttachmentInfo& a : attachments) total += a.bytes_per_pixel;
    return total;
}

Result<GBuffer> createGBuffer(int width, int height, bool with_ids, bool with_emission) {
    GBuffer g;
    g.width = width;
    g.height = height;
    g.position = gl::Texture2D::create("gbuffer position", kPositionFormat, width, height);
    g.normal = gl::Texture2D::create("gbuffer normal+material", kNormalFormat, width, height);
    g.albedo = gl::Texture2D::create("gbuffer albedo", kAlbedoFormat, width, height);
    if (with_ids) g.ids = gl::Texture2D::create("gbuffer ids", kIdsFormat, width, height);
    g.depth = gl::Texture2D::create("gbuffer depth", kDepthFormat, width, height);
    g.framebuffer = gl::Framebuffer::create("gbuffer");
    g.framebuffer.attachColor(0, g.position);
    g.framebuffer.attachColor(1, g.normal);
    g.framebuffer.attachColor(2, g.albedo);
    if (with_ids) g.framebuffer.attachColor(3, g.ids);
    if (with_emission) {
        g.emission = gl::Texture2D::create("gbuffer emission", kEmissionFormat, width, height);
        g.framebuffer.attachColor(4, g.emission);
    }
    g.framebuffer.attachDepth(g.depth);
    // Fragment outputs keep fixed locations (ids 3, emission 4) whatever is allocated.
    g.framebuffer.setDrawBuffers({true, true, true, with_ids, with_emission});
    if (auto ok = g.framebuffer.checkComplete("gbuffer"); !ok) return std::unexpected(ok.error());
    return g;
}

Result<HdrTarget> createHdrTarget(int width, int height, const gl::Texture2D* shared_depth,
                                  bool with_terms) {
    HdrTarget t;
    t.color = gl::Texture2D::create("hdr radiance", GL_RGBA32F, width, height);
    if (with_terms) {
        const char* names[kTermAttachments] = {"ambient", "diffuse", "specular", "emission", "light count"};
        for (const char* name : names)
            t.terms.push_back(gl::Texture2D::create(std::string("hdr ") + name, GL_RGBA32F, width, height));
    }
    if (!shared_depth)
        t.own_depth = gl::Texture2D::create("hdr depth", GL_DEPTH_COMPONENT32F, width, height);
    t.framebuffer = gl::Framebuffer::create("hdr");
    t.framebuffer.attachColor(0, t.color);
    for (std::size_t i = 0; i < t.terms.size(); ++i) t.framebuffer.attachColor(int(i) + 1, t.terms[i]);
    t.framebuffer.attachDepth(shared_depth ? *shared_depth : t.own_depth);
    t.framebuffer.setDrawBuffers(1 + int(t.terms.size()));
    if (auto ok = t.framebuffer.checkComplete("hdr"); !ok) return std::unexpected(ok.error());
    return t;
}

}  // namespace gbr
