#include "passes/present_pass.h"

#include "passes/frame_context.h"
#include "passes/target_pool.h"

#include <cstring>

namespace gbr {

namespace {

// The bound read framebuffer's colour, rows flipped to top-down (GL rows are bottom-up).
ImageRGBA8 readDisplayPixels(int width, int height) {
    ImageRGBA8 image{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 4)};
    std::vector<std::uint8_t> bottom_up(image.pixels.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    const std::size_t row = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::memcpy(&image.pixels[std::size_t(y) * row], &bottom_up[std::size_t(height - 1 - y) * row], row);
    return image;
}

}  // namespace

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
            display = readDisplayPixels(w, h);
        }
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
