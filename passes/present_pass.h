// Present pass (gbr view): the 8-bit display target, made by the tonemap pass (final image)
// or the debug-view pass, blitted into the window's default framebuffer; with a capture it
// also reads the presented pixels back (screenshots). A side-effect pass: the frame's output
// when RenderOptions::display is set, in place of the readback.
// Reads: display.color.
#pragma once

#include "frame/pass_graph.h"
#include "image/image.h"
#include "passes/display_target.h"

namespace gbr {

struct FrameContext;

// With RenderOptions::capture, the presented pixels go to `display` (and nothing else).
void addPresentPass(PassGraph& graph, const FrameContext& frame, ImageRGBA8& display);

}  // namespace gbr
