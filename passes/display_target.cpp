#include "passes/display_target.h"

#include "passes/frame_context.h"
#include "passes/pass_state.h"
#include "passes/target_pool.h"

namespace gbr {

Result<const gl::Program*> beginDisplayPass(PassResources& res, const FrameContext& frame, const char* fragment,
                                            const gl::Texture2D& source) {
    auto program = frame.programs->get("fullscreen.vert", fragment, ShaderFeatures{});
    if (!program) return std::unexpected(program.error());
    auto fb = res.framebuffer({resource::kDisplayColor});
    if (!fb) return std::unexpected(fb.error());
    (*fb)->bind();
    applyPassState({.viewport_width = res.width(), .viewport_height = res.height()});
    source.bind(0);  // layout(binding = 0) in tonemap.frag and debug_view.frag
    return *program;
}

}  // namespace gbr
