#include "passes/decode_pass.h"

#include "frame/gbuffer_layout.h"
#include "passes/draw_fullscreen.h"
#include "passes/frame_context.h"
#include "passes/pass_state.h"
#include "passes/target_pool.h"

#include <limits>

namespace gbr {

void addDecodePass(PassGraph& graph, const FrameContext& frame) {
    const GBufferLayout& layout = gbufferLayout(frame.plan.layout);
    const auto present = layout.present(frame.plan.features.write_ids, frame.plan.features.emissive_textures);
    std::vector<std::string> reads;
    for (const GBufferAttachment& a : present)
        if (a.unit >= 0 || a.location < 0) reads.push_back(a.resource());
    reads.push_back(resource::kMaterials);  // the emission
    const TextureDesc rgba32f{PixelFormat::RGBA32F};
    PassDeclaration pass{
        .name = "decode",
        .reads = reads,
        .writes = {resource::kDecodedPosition, resource::kDecodedNormal, resource::kDecodedAlbedo},
        .creates = {{resource::kDecodedPosition, rgba32f}, {resource::kDecodedNormal, rgba32f},
                    {resource::kDecodedAlbedo, rgba32f}},
        .enabled = frame.options.dump,
        .reason = frame.options.dump ? "the dump's P, N, albedo and material, decoded from the G-buffer"
                                     : "no dump reads the decoded G-buffer",
    };
    pass.execute = [&frame, present](PassResources& res) -> Result<void> {
        ShaderFeatures features = frame.plan.features;
        features.textures = false;
        features.write_ids = false;
        features.write_terms = false;
        auto program = frame.programs->get("fullscreen.vert", "gbuffer_decode.frag", features);
        if (!program) return std::unexpected(program.error());
        // No depth attachment: the decode samples the depth (see the lighting pass).
        auto fb = res.framebuffer({resource::kDecodedPosition, resource::kDecodedNormal, resource::kDecodedAlbedo});
        if (!fb) return std::unexpected(fb.error());
        const gl::Framebuffer& target = **fb;
        target.bind();
        // Background: distance +inf, material -1, no albedo (SPEC 7's background values).
        const float inf = std::numeric_limits<float>::infinity();
        const float position[4] = {0.0f, 0.0f, 0.0f, inf};
        const float normal[4] = {0.0f, 0.0f, 0.0f, -1.0f};
        const float albedo[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, position);
        glClearNamedFramebufferfv(target.id(), GL_COLOR, 1, normal);
        glClearNamedFramebufferfv(target.id(), GL_COLOR, 2, albedo);
        applyPassState({.viewport_width = res.width(), .viewport_height = res.height()});
        for (const GBufferAttachment& a : present)
            if (a.unit >= 0) res.texture(a.resource()).bind(GLuint(a.unit));
        // Shading space to world in double, then to float: P_world = R (p - eye_shading) + eye.
        (*program)->set("u_shading_to_world", glm::mat4(glm::inverse(frame.view.worldToShading())));
        drawFullscreen(**program, *frame.fullscreen);
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
