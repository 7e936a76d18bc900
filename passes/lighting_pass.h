// Lighting pass, strategy deferred-naive: a fullscreen triangle depth-tested against the
// G-buffer so only covered pixels run; each loops over the whole light list.
// Reads: G-buffer position, normal, albedo, depth; lights; materials. Writes: HDR radiance.
#pragma once

#include "passes/gbuffer.h"
#include "gl/vertex_array.h"
#include "passes/program_cache.h"

namespace gbr {

// `fullscreen` is an attribute-less vertex array (core profile needs one bound to draw).
Result<void> runDeferredLightingPass(const GBuffer& gbuffer, const ShaderFeatures& features,
                                     const gl::VertexArray& fullscreen, HdrTarget& target,
                                     ProgramCache& programs);

// Clears the HDR target to the background colour with alpha 0 (no surface).
void clearHdrTarget(const HdrTarget& target, const glm::vec3& background, bool clear_depth);

}  // namespace gbr
