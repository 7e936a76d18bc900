#include "passes/tonemap_pass.h"

#include "passes/display_target.h"
#include "passes/draw_fullscreen.h"
#include "passes/frame_context.h"
#include "passes/lighting_pass.h"
#include "passes/target_pool.h"

namespace gbr {

void addTonemapPass(PassGraph& graph, const FrameContext& frame) {
    const auto& display = frame.options.display;
    const bool final_view = display && display->view == DisplayView::Final;
    // A debug view shows a G-buffer layer or a lighting term; without a G-buffer the window
    // keeps showing the final image rather than nothing.
    const bool instead_of_view = display && !final_view && !strategyUsesGBuffer(frame.plan.strategy);
    std::string reason = "no window to present to";
    if (final_view) reason = "the final image: exposure, tonemap and sRGB on the GPU";
    else if (instead_of_view)
        reason = std::string("view ") + displayViewName(display->view) + " needs a G-buffer; strategy " +
                 strategyName(frame.plan.strategy) + " has none: the final image instead";
    else if (display) reason = std::string("view ") + displayViewName(display->view) + " replaces the final image";
    const bool encoded_by_lighting = lightingEncodesDisplay(frame);
    if (encoded_by_lighting) reason = "the lighting pass writes the display image itself (nothing between reads the radiance)";
    PassDeclaration pass{
        .name = "tonemap",
        .reads = {resource::kFinalRadiance},
        .writes = {resource::kDisplayColor},
        .creates = {{resource::kDisplayColor, TextureDesc{PixelFormat::RGBA8}}},
        .enabled = (final_view || instead_of_view) && !encoded_by_lighting,
        .reason = reason,
    };
    pass.execute = [&frame](PassResources& res) -> Result<void> {
        auto program = beginDisplayPass(res, frame, "tonemap.frag", res.texture(resource::kFinalRadiance));
        if (!program) return std::unexpected(program.error());
        (*program)->set("u_exposure", float(frame.image.exposure));
        (*program)->set("u_tonemap", int(frame.image.tonemap));
        drawFullscreen(**program, *frame.fullscreen);
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
