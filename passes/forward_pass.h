// Strategy forward (the baseline): no G-buffer; every opaque fragment loops over all lights.
// Reads: opaque scene surfaces, lights. Creates: the HDR radiance and its own depth.
#pragma once

#include "frame/pass_graph.h"

#include <cstdint>

namespace gbr {

struct FrameContext;

// The fragments that ran the lighting shader (an occlusion query, overdraw included) go to
// `shaded_fragments` (and nothing else).
void addForwardOpaquePass(PassGraph& graph, const FrameContext& frame, std::uint64_t& shaded_fragments);

}  // namespace gbr
