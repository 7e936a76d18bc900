// Toon outline (SPEC 4.2): a fullscreen pass that sets pixels at depth or normal
// discontinuities of the G-buffer to ImageSettings::outline's colour, width_px wide, on the
// nearer side of each edge. Deferred strategies only (forward has no G-buffer to read).
// Reads: the outline request, G-buffer depth and normal, HDR radiance. Writes: HDR radiance.
//
// Which pixels are edges (silhouette, depth step, crease, each on the nearer side) and the
// thresholds are stated once in util/outline_rule.h, which the CPU reference applies too;
// this pass hands the thresholds to shaders/outline.frag as uniforms.
// Transparent surfaces are not in the G-buffer and get no outline of their own.
#pragma once

#include "frame/pass_graph.h"
#include "util/outline_rule.h"

namespace gbr {

struct FrameContext;

void addOutlinePass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
