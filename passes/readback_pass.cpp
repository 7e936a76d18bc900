#include "passes/readback_pass.h"

#include "frame/gbuffer_layout.h"
#include "passes/frame_context.h"
#include "passes/lighting_strategies.h"
#include "passes/read_pixels.h"
#include "passes/target_pool.h"

#include <cstddef>

namespace gbr {

namespace {

// One frame-sized buffer, its rows flipped in place (passes/read_pixels.h says why).
template <class T>
std::vector<T> readTopDown(const gl::Texture2D& texture, GLenum format, GLenum type, int components) {
    const int width = texture.width(), height = texture.height();
    const std::size_t row = std::size_t(width) * std::size_t(components);
    std::vector<T> pixels(row * std::size_t(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(texture.id(), 0, format, type, GLsizei(pixels.size() * sizeof(T)), pixels.data());
    flipRowsInPlace(pixels, row, height);
    return pixels;
}

std::vector<float> readRgba(const gl::Texture2D& texture) { return readTopDown<float>(texture, GL_RGBA, GL_FLOAT, 4); }

}  // namespace

void addReadbackPass(PassGraph& graph, const FrameContext& frame, FrameReadback& readback) {
    const std::string ids = gbufferLayout(frame.plan.layout).attachment("ids").resource();
    const bool deferred = strategyUsesGBuffer(frame.plan.strategy);
    const bool want_ids = (frame.options.write_ids || frame.options.dump) && deferred;
    const bool dump = frame.options.dump;
    const std::string terms = litTerms(frame.plan.strategy);
    std::vector<std::string> reads = {resource::kFinalRadiance};
    if (want_ids) reads.push_back(ids);
    if (dump)
        for (const std::string& r : {std::string(resource::kDecodedPosition), std::string(resource::kDecodedNormal),
                                     std::string(resource::kDecodedAlbedo), terms})
            reads.push_back(r);
    std::string reason = "linear radiance to the CPU";
    if (dump) reason += ", the decoded G-buffer and the lighting terms for the dump";
    else if (want_ids) reason += ", object and triangle ids";

    graph.addPass({
        .name = "readback",
        .reads = reads,
        .writes = {},
        .creates = {},
        .enabled = true,
        .reason = reason,
        .side_effect = true,
        .execute = [&out = readback, ids, want_ids, dump, terms](PassResources& res) -> Result<void> {
            const gl::Texture2D& radiance = res.texture(resource::kFinalRadiance);
            out.radiance.width = radiance.width();
            out.radiance.height = radiance.height();
            out.radiance.pixels = readRgba(radiance);
            if (dump) {
                DumpBuffers d;
                d.world_position = readRgba(res.texture(resource::kDecodedPosition));
                d.world_normal = readRgba(res.texture(resource::kDecodedNormal));
                d.albedo = readRgba(res.texture(resource::kDecodedAlbedo));
                for (int i = 0; i < int(std::size(kDumpTerms)); ++i)
                    d.*kDumpTerms[i].values = readRgba(res.texture(terms, i));
                out.dump = std::move(d);
            }
            if (want_ids) {
                const auto raw = readTopDown<std::uint32_t>(res.texture(ids), GL_RG_INTEGER, GL_UNSIGNED_INT, 2);
                out.object_ids.resize(raw.size() / 2);
                out.primitive_ids.resize(raw.size() / 2);
                for (std::size_t i = 0; i < out.object_ids.size(); ++i) {
                    out.object_ids[i] = float(raw[2 * i]) - 1.0f;
                    out.primitive_ids[i] = float(raw[2 * i + 1]) - 1.0f;
                }
            }
            return {};
        },
    });
}

}  // namespace gbr
