// The toon outline's rule (SPEC 4.2), stated once for both sides: the GL outline pass
// (passes/outline_pass.cpp, which hands these to shaders/outline.frag as uniforms) and the
// CPU reference (engine/reference/outline.cpp, which applies the same rule in double).
// Plain data, no GL.
//
// A pixel p with an opaque surface is an edge pixel when, for some k in 1..W
// (W = outlineWidthPixels(width_px)) and either axis, with a = p - k and b = p + k:
//   - a or b sees the background (silhouette);
//   - both lie inside the image and the second difference q(a) + q(b) - 2 q(p) is below
//     -kOutlineDepthThreshold * s(p), with q = 1 / view distance and s = q under a perspective
//     camera, q = -distance and s = distance under an orthographic one (a depth step of about
//     5% of the distance, seen from its nearer side);
//   - the normal at p and at a (or b) differ by more than kOutlineCreaseDegrees and p is not
//     behind that sample: distance(p) <= distance(sample) * kOutlineNearSideFactor.
#pragma once

#include <algorithm>
#include <cmath>

namespace gbr {

inline constexpr double kOutlineDepthThreshold = 0.05;
inline constexpr double kOutlineCreaseDegrees = 30.0;
// "p is not behind the other sample", within 0.1%: creases and contacts go to the nearer side.
inline constexpr double kOutlineNearSideFactor = 1.001;
// A wider outline costs 8 texel fetches per pixel per extra pixel of width; beyond this the
// pass caps the width and the frame plan warns (engine/frame/frame_plan.cpp).
inline constexpr int kMaxOutlineWidthPx = 32;

// The width in whole pixels the pass draws for `width_px` (at least 1, at most the cap). Under
// --samples N the GL path renders N times larger and asks for N x width_px
// (render/supersample.cpp), so the cap applies on the sample grid.
inline int outlineWidthPixels(double width_px) {
    if (!(width_px < double(kMaxOutlineWidthPx))) return kMaxOutlineWidthPx;  // NaN too
    return std::clamp(int(std::lround(width_px)), 1, kMaxOutlineWidthPx);
}

// Whether `width_px` asks for more than the pass draws (the plan's warning).
inline bool outlineWidthClamped(double width_px) {
    return !(width_px < double(kMaxOutlineWidthPx) + 0.5);  // lround would exceed the cap
}

}  // namespace gbr
