// Geometry pass: opaque and alpha-masked surfaces into the G-buffer, reversed-Z depth.
// Reads: scene surfaces, frame uniforms. Writes: every G-buffer attachment.
#pragma once

#include "passes/gbuffer.h"
#include "passes/program_cache.h"
#include "passes/scene_resources.h"
#include "render/view.h"

namespace gbr {

struct GeometryPassInput {
    const SceneResources& scene;
    const ViewSetup& view;
    ShaderFeatures features;  // textures and write_ids matter here
};

Result<void> runGeometryPass(const GeometryPassInput& in, GBuffer& target, ProgramCache& programs);

// The depth state every surface pass uses: reversed-Z, clear to 0, nearer is greater.
void setReversedZDepth(bool write);

}  // namespace gbr
