// Each lighting strategy adds its passes to the frame graph through one function, here, so
// that a new strategy is one more case and one more pass file (SPEC 5's table).
#pragma once

#include "frame/pass_graph.h"

namespace gbr {

struct FrameContext;

// deferred-naive: the lighting pass; forward: forward-opaque; tiled and clustered: light
// culling, then the lighting pass over the lists.
void addLightingStrategyPasses(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
