// Debug-view pass (gbr view, keys 2..9): one layer of the decode pass (C_dif, world N, world
// P, view-axis depth) or of the lighting pass's terms (ambient, diffuse, specular, light
// count) mapped to 8-bit display values, as docs/viewer.md defines each mapping; the
// light-count view draws a colour legend. It reads only its view's source, so the graph runs
// the decode pass, or allocates the terms, only for views that show them.
// Reads: decoded.albedo, decoded.normal, decoded.position or hdr.terms.
// Creates: display.color (RGBA8), in place of the tonemap pass.
#pragma once

#include "frame/pass_graph.h"

namespace gbr {

struct FrameContext;

void addDebugViewPass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
