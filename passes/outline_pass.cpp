#include "passes/outline_pass.h"

#include "frame/gbuffer_layout.h"
#include "passes/draw_fullscreen.h"
#include "passes/frame_context.h"
#include "passes/pass_state.h"
#include "passes/target_pool.h"
#include "util/pi.h"

#include <cmath>

namespace gbr {

void addOutlinePass(PassGraph& graph, const FrameContext& frame) {
    const GBufferLayout& layout = gbufferLayout(frame.plan.layout);
    PassDeclaration pass{
        .name = "outline",
        .reads = {resource::kOutlineRequest, kDepthAttachment, layout.attachment("normal").resource()},
        .modifies = {{resource::kBlendedRadiance, resource::kFinalRadiance}},
        .enabled = true,
        .reason = "outline requested: depth and normal discontinuities of the G-buffer",
    };
    pass.execute = [&frame, &layout](PassResources& res) -> Result<void> {
        ShaderFeatures features;
        features.gbuffer = layout.kind;
        auto program = frame.programs->get("fullscreen.vert", "outline.frag", features);
        if (!program) return std::unexpected(program.error());
        // The radiance alone is attached: this pass samples the G-buffer depth, so attaching it
        // too would be a feedback loop.
        auto fb = res.framebuffer({resource::kFinalRadiance});
        if (!fb) return std::unexpected(fb.error());
        (*fb)->bind();
        applyPassState({.viewport_width = res.width(), .viewport_height = res.height()});
        const GBufferAttachment& depth = layout.attachment(kDepthAttachment);
        const GBufferAttachment& normal = layout.attachment("normal");
        res.texture(depth.resource()).bind(GLuint(depth.unit));
        res.texture(normal.resource()).bind(GLuint(normal.unit));
        const Outline& outline = *frame.image.outline;
        const gl::Program& p = **program;
        p.set("u_outline_color", glm::vec4(glm::vec3(outline.color), 1.0f));
        p.set("u_outline_width", outlineWidthPixels(outline.width_px));
        p.set("u_depth_threshold", float(kOutlineDepthThreshold));
        p.set("u_crease_cos", float(std::cos(kOutlineCreaseDegrees * kPi / 180.0)));
        p.set("u_near_side", float(kOutlineNearSideFactor));
        drawFullscreen(p, *frame.fullscreen);
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
