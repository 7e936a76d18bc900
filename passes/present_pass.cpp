#include "passes/present_pass.h"

#include "passes/frame_context.h"
#include "passes/read_pixels.h"
#include "passes/target_pool.h"

namespace gbr {

void addPresentPass(PassGraph& graph, const FrameContext& frame, ImageRGBA8& display) {
    const bool to_window = frame.options.display && frame.options.display->to_window;
    const bool capture = frame.options.display && frame.options.display->capture;
    PassDeclaration pass{
        .name = "present",
        .reads = {resource::kDisplayColor},
        .writes = {},
        .enabled = frame.options.display.has_value(),
        .reason = std::string(to_window ? "the display target into the window" : "no window: the display target only") +
                  (capture ? ", read back for a screenshot" : ""),
        .side_effect = true,
    };
    pass.execute = [&frame, &display, to_window, capture](PassResources& res) -> Result<void> {
        auto fb = res.framebuffer({resource::kDisplayColor});
        if (!fb) return std::unexpected(fb.error());
        const GLuint source = (*fb)->id();
        const int w = res.width(), h = res.height();
        if (to_window) {
            // The target holds encoded values already: nothing may encode them again.
            glDisable(GL_FRAMEBUFFER_SRGB);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
            glDrawBuffer(GL_BACK);
            glBlitNamedFramebuffer(source, 0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
        if (capture) {
            // What the window will show: its back buffer after the blit (or, with no window,
            // the target itself).
            if (to_window) {
                glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
                glReadBuffer(GL_BACK);
            } else {
                glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
                glNamedFramebufferReadBuffer(source, GL_COLOR_ATTACHMENT0);
            }
            display = ImageRGBA8{w, h, readFramebufferRgba8TopDown(w, h)};
        }
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
