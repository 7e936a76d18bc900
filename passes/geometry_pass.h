// Geometry pass: opaque and alpha-masked surfaces into the G-buffer of the frame's layout,
// reversed-Z float depth. Reads: opaque scene surfaces. Creates: every attachment the
// layout has in this frame (ids only when read, emission only with emissive textures).
#pragma once

#include "frame/pass_graph.h"

namespace gbr {

struct FrameContext;

void addGeometryPass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
