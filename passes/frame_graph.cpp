#include "passes/frame_graph.h"

#include "passes/decode_pass.h"
#include "passes/frame_context.h"
#include "passes/geometry_pass.h"
#include "passes/lighting_pass.h"
#include "passes/lighting_strategies.h"
#include "passes/outline_pass.h"
#include "passes/readback_pass.h"
#include "passes/shadow_pass.h"
#include "passes/transparency_pass.h"
// gbr view: the frame ends on the GPU.
#include "passes/debug_view_pass.h"
#include "passes/present_pass.h"
#include "passes/tonemap_pass.h"

namespace gbr {

Result<PassGraph> buildFrameGraph(const FrameContext& frame, const FrameOutputs& outputs) {
    using namespace resource;
    PassGraph graph;
    graph.addInput(kOpaqueSurfaces, true);
    graph.addInput(kLights, true);
    graph.addInput(kLightReach, true);
    graph.addInput(kMaterials, true);
    // Imported tables (passes/frame_tables.h): the light list's records and reach spheres,
    // the material table, and the renderer's growable light-list buffers (tiled, clustered),
    // which light-culling modifies.
    graph.addInput(kLightCells, true);
    graph.addInput(kLightIndices, true);
    graph.addInput(kShadowRecords, !frame.plan.shadow_maps.empty(), "no light casts a shadow");
    graph.addInput(kTransparentSurfaces, frame.plan.transparent_draws > 0 || frame.options.disable_skips,
                   "no transparent material");
    graph.addInput(kOutlineRequest, frame.image.outline.has_value(), "no outline requested");

    addShadowPass(graph, frame, outputs.shadows);
    addGeometryPass(graph, frame);
    addLightingStrategyPasses(graph, frame, outputs);
    addTransparencyPass(graph, frame);
    addOutlinePass(graph, frame);
    addDecodePass(graph, frame);
    if (frame.options.display) {  // to a window: tonemap or a debug view, presented
        addTonemapPass(graph, frame);
        addDebugViewPass(graph, frame);
        addPresentPass(graph, frame, outputs.readback.display);
    } else {
        addReadbackPass(graph, frame, outputs.readback);
    }
    // disable_skips writes the ids although nothing reads them (to show they change nothing).
    if (frame.options.disable_skips && frame.plan.features.write_ids &&
        strategyUsesGBuffer(frame.plan.strategy))
        graph.addOutput(gbufferLayout(frame.plan.layout).attachment("ids").resource());
    if (auto ok = graph.compile(); !ok) return std::unexpected(ok.error());
    return graph;
}

}  // namespace gbr
