// The shadow-map pass (SPEC 4.5, 5): every kept shadow-casting light's views (a spot's
// perspective, a point light's six cube faces, a directional light's orthographic fit to the
// scene) drawn into the layers of one R32F 2D array, `shadow.maps`, as distances from the
// light (frame/shadow_plan.h). Opaque and alpha-masked surfaces cast (masked ones alpha-tested
// as the geometry pass tests them), from either side; blended ones cast nothing. Skipped, with
// its reason, when no kept light casts a shadow.
//
// Every pass that shades through shaders/common/shading.glsl reads the maps it declares with
// addShadowReads and binds them with bindShadowMaps.
#pragma once

#include "frame/pass_graph.h"
#include "passes/frame_context.h"
#include "passes/target_pool.h"

#include <string>
#include <vector>

namespace gbr {

// The map array is Persistent: a layer whose view is the one it was last drawn with (the
// frame's ShadowMapCache) keeps its texels, so a steady frame draws no map and a moving light
// redraws only its own layers. `stats` gets what was drawn.
void addShadowPass(PassGraph& graph, const FrameContext& frame, ShadowPassStats& stats);

// The frame's shadow inputs (the map records and the map array) as reads, when it has maps.
void addShadowReads(std::vector<std::string>& reads, const FrameContext& frame);

// Binds the map array at its unit for a pass that declared it (the records are an imported
// table, bound with the other declared tables), or unbinds the unit.
void bindShadowMaps(const PassResources& res, const FrameContext& frame);

}  // namespace gbr
