// Present pass (gbr view): the 8-bit display target, made by the tonemap pass (final image)
// or the debug-view pass, blitted into the window's default framebuffer; with a capture it
// also reads the presented pixels back (screenshots). A side-effect pass: the frame's output
// when RenderOptions::display is set, in place of the readback.
// Reads: display.color.
#pragma once

#include "frame/pass_graph.h"
#include "passes/display_target.h"

namespace gbr {

struct FrameContext;

void addPresentPass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
