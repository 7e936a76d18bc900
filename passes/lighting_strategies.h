// Each lighting strategy adds its passes to the frame graph through one function, here, so
// that a new strategy is one more case and one more pass file (SPEC 5's table).
#pragma once

#include "frame/frame_plan.h"
#include "frame/pass_graph.h"

#include <string>

namespace gbr {

struct FrameContext;
struct FrameOutputs;

// deferred-naive: the lighting pass; forward: forward-opaque; tiled and clustered: light
// culling, then the lighting pass over the lists. Each pass gets its own member of `outputs`.
void addLightingStrategyPasses(PassGraph& graph, const FrameContext& frame, const FrameOutputs& outputs);

// The versions of the radiance and of the dump's terms that a strategy's passes leave: the
// lighting pass's own, or the light volumes' sums over them (strategy volumes).
std::string litRadiance(LightingStrategy strategy);
std::string litTerms(LightingStrategy strategy);

}  // namespace gbr
