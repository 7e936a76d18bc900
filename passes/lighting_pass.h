// Lighting pass, strategy deferred-naive: a fullscreen triangle with no depth test; the
// G-buffer decode discards the pixels without geometry (depth 0), and each covered pixel
// loops over the whole light list.
// Reads: the G-buffer (through common/gbuffer.glsl's decode), depth, lights.
// Creates: the HDR radiance (cleared to the background, alpha 0) and, for dumps, the terms;
// or, where lightingEncodesDisplay, the finished display image instead of the radiance.
#pragma once

#include "frame/gbuffer_layout.h"
#include "frame/pass_graph.h"
#include "passes/readback_pass.h"

#include <iterator>

namespace gbr {

struct FrameContext;

// Whether the lighting pass writes the finished 8-bit display image itself (exposure, the
// tonemap operator, sRGB and quantisation of common/display.glsl, the tonemap pass's own
// function, so the bytes are the same) instead of the HDR radiance: the frame ends with the
// final view in display.color (a window, the benchmark), its strategy lights in the one
// fullscreen pass (deferred-naive, tiled, clustered), and nothing after lighting reads the
// radiance (no transparent surface, no outline, no dump). This saves the tonemap pass and
// the RGBA32F radiance target. disable_skips keeps both, so tests can compare the images.
bool lightingEncodesDisplay(const FrameContext& frame);

// `light_lists`: 0 every light (deferred-naive), 1 per-tile, 2 per-cluster lists (then the
// pass also reads light.cells and light.indices from the light-culling pass).
// `local_lights` false: ambient, emission and directional lights only, point and spot lights
// compiled out (strategy volumes, whose light-volume pass adds them after).
// `culling` (light lists only): what the light-culling pass before it published.
struct LightCullingResult;
void addDeferredLightingPass(PassGraph& graph, const FrameContext& frame, unsigned light_lists = 0,
                             bool local_lights = true, const LightCullingResult* culling = nullptr);

namespace resource {
inline constexpr const char* kLightCells = "light.cells";
inline constexpr const char* kLightIndices = "light.indices";
// What light-culling writes into them this frame, which the lighting pass reads.
inline constexpr const char* kCulledLightCells = "light.cells@light-culling";
inline constexpr const char* kCulledLightIndices = "light.indices@light-culling";
}  // namespace resource

// What a pass that lights the G-buffer reads: the layout's attachments present this frame
// (sampled ones and the depth), the light and material tables, and the shadow maps if any;
// and those attachments, to bind.
std::vector<GBufferAttachment> lightingAttachments(const FrameContext& frame);
std::vector<std::string> lightingReads(const FrameContext& frame);
// The lighting pass's declaration before a strategy's additions: named "lighting", reading
// lightingReads, creating and writing the radiance (and for dumps the terms).
PassDeclaration lightingPassDeclaration(const FrameContext& frame, std::string reason);

// The HDR targets every lighting strategy creates: the radiance, and the dump's terms (one
// layer each, passes/readback_pass.h's kDumpTerms) when the frame is dumped.
inline constexpr int kTermLayers = int(std::size(kDumpTerms));
std::vector<ResourceCreation> hdrTargetCreations(bool with_terms);

}  // namespace gbr
