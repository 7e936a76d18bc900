#include "passes/lighting_strategies.h"

#include "passes/culled_lighting_pass.h"
#include "passes/forward_pass.h"
#include "passes/frame_context.h"
#include "passes/lighting_pass.h"
#include "passes/volume_lighting_pass.h"

#include <stdexcept>

namespace gbr {

void addLightingStrategyPasses(PassGraph& graph, const FrameContext& frame, const FrameOutputs& outputs) {
    switch (frame.plan.strategy) {
        case LightingStrategy::DeferredNaive: addDeferredLightingPass(graph, frame); return;
        case LightingStrategy::Forward: addForwardOpaquePass(graph, frame, outputs.forward_fragments); return;
        case LightingStrategy::Volumes: addVolumePasses(graph, frame); return;
        case LightingStrategy::Tiled: addTiledPasses(graph, frame, outputs.culling); return;
        case LightingStrategy::Clustered: addClusteredPasses(graph, frame, outputs.culling); return;
        case LightingStrategy::Auto: break;
    }
    throw std::logic_error("frame graph: the plan's strategy is unresolved");
}

std::string litRadiance(LightingStrategy strategy) {
    return strategy == LightingStrategy::Volumes ? versionName(resource::kRadiance, kLightVolumesPass)
                                                 : std::string(resource::kRadiance);
}

std::string litTerms(LightingStrategy strategy) {
    return strategy == LightingStrategy::Volumes ? versionName(resource::kTerms, kLightVolumesPass)
                                                 : std::string(resource::kTerms);
}

}  // namespace gbr
