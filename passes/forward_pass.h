// Strategy forward (the baseline): no G-buffer; every opaque fragment loops over all lights.
// Reads: opaque scene surfaces, lights. Creates: the HDR radiance and its own depth.
#pragma once

#include "frame/pass_graph.h"

namespace gbr {

struct FrameContext;

void addForwardOpaquePass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
