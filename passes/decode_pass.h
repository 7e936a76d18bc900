// Decode pass (gbr dump; the viewer's debug views later): the G-buffer of the frame's layout
// decoded on the GPU by common/gbuffer.glsl into world-space P and N, the material index, the
// view-axis distance and C_dif, so that no CPU code knows an encoding.
// Reads: the G-buffer, depth. Creates: decoded.position, decoded.normal, decoded.albedo.
#pragma once

#include "frame/pass_graph.h"

namespace gbr {

struct FrameContext;

void addDecodePass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
