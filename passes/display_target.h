// The display target of a frame for a window (gbr view): 8-bit display values written by the
// tonemap pass or the debug-view pass and presented by the present pass; and the start both
// writers share.
#pragma once

#include "gl/program.h"
#include "gl/texture.h"
#include "util/error.h"

namespace gbr {

struct FrameContext;
class PassResources;

namespace resource {
// RGBA8 display values (tonemapped and sRGB-encoded, or a debug view's mapping).
inline constexpr const char* kDisplayColor = "display.color";
}  // namespace resource

// Binds display.color as the target over the whole frame, `source` on the unit the display
// shaders sample (binding 0), and returns `fragment`'s program over fullscreen.vert; the
// caller sets its uniforms, then draws with drawFullscreen (passes/draw_fullscreen.h).
Result<const gl::Program*> beginDisplayPass(PassResources& res, const FrameContext& frame, const char* fragment,
                                            const gl::Texture2D& source);

}  // namespace gbr
