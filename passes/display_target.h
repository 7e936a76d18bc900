// The display target of a frame for a window (gbr view, gbr bench): resource::kDisplayColor's
// 8-bit display values, written by the tonemap pass or the debug-view pass (or by the
// lighting pass itself, passes/lighting_pass.h) and presented by the present pass; and the
// start the two display passes share.
#pragma once

#include "frame/pass_graph.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "util/error.h"

namespace gbr {

struct FrameContext;
class PassResources;

// Binds display.color as the target over the whole frame, `source` on the unit the display
// shaders sample (binding 0), and returns `fragment`'s program over fullscreen.vert; the
// caller sets its uniforms, then draws with drawFullscreen (passes/draw_fullscreen.h).
Result<const gl::Program*> beginDisplayPass(PassResources& res, const FrameContext& frame, const char* fragment,
                                            const gl::Texture2D& source);

}  // namespace gbr
