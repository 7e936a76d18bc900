// The frame's graph, put together in one place: the scene's inputs, then the geometry pass,
// the lighting strategy's passes, transparency, outline, decode and the readback (for a
// window instead: the tonemap or a debug view, then the present), each added by its own
// file's add function. Building needs no GL context (gbr info, --explain plan with it);
// executing does.
#pragma once

#include "frame/pass_graph.h"
#include "util/error.h"

namespace gbr {

struct FrameContext;
struct FrameOutputs;

// Declares and compiles the frame's graph; the passes write their CPU-side results into
// `outputs` (each pass its own member), which must outlive the graph. An error here is a
// programmer error in a pass's declaration (an unknown resource, a pass without an execute
// function).
Result<PassGraph> buildFrameGraph(const FrameContext& frame, const FrameOutputs& outputs);

}  // namespace gbr
