// Toon outline (SPEC 4.2): a fullscreen pass that sets pixels at depth or normal
// discontinuities of the G-buffer to ImageSettings::outline's colour, width_px wide, on the
// nearer side of each edge. Deferred strategies only (forward has no G-buffer to read).
// Reads: the outline request, G-buffer depth and normal, HDR radiance. Writes: HDR radiance.
//
// A pixel p with a surface is an edge pixel when, for some k in 1..width and either axis,
// with a = p - k and b = p + k along that axis:
//   - a or b sees the background (silhouette);
//   - the second difference q(a) + q(b) - 2 q(p) < -kOutlineDepthThreshold * q(p), with
//     q = 1 / view distance (perspective; -distance and a distance scale for orthographic),
//     which is zero on any plane and negative on the near side of a step: a step of about 5%
//     of the distance is an edge;
//   - the normal turns by more than kOutlineCreaseDegrees towards a or b and p is not behind
//     that sample (within 0.1%), so creases and contacts are outlined on the nearer side.
// Transparent surfaces are not in the G-buffer and get no outline of their own.
#pragma once

#include "frame/pass_graph.h"

namespace gbr {

struct FrameContext;

inline constexpr double kOutlineDepthThreshold = 0.05;
inline constexpr double kOutlineCreaseDegrees = 30.0;
// A wider outline costs 8 texel fetches per pixel per extra pixel of width; beyond this the
// pass caps the width (and the plan says so).
inline constexpr int kMaxOutlineWidthPx = 32;

// The width in whole pixels the pass draws for `width_px` (at least 1, at most the cap).
int outlineWidthPixels(double width_px);

void addOutlinePass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
