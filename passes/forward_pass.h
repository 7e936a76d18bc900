// Strategy forward (the baseline): no G-buffer; every opaque fragment loops over all lights.
// Reads: opaque scene surfaces, lights, materials. Writes: HDR radiance and its own depth.
#pragma once

#include "passes/gbuffer.h"
#include "passes/program_cache.h"
#include "passes/scene_resources.h"
#include "render/view.h"

namespace gbr {

Result<void> runForwardOpaquePass(const SceneResources& scene, const ViewSetup& view,
                                  const ShaderFeatures& features, HdrTarget& target,
                                  ProgramCache& programs);

}  // namespace gbr
