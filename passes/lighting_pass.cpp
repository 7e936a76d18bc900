#include "passes/lighting_pass.h"

#include "passes/bindings.h"
#include "passes/geometry_pass.h"

namespace gbr {

void clearHdrTarget(const HdrTarget& target, const glm::vec3& background, bool clear_depth) {
    const float color[4] = {background.r, background.g, background.b, 0.0f};
    glClearNamedFramebufferfv(target.framebuffer.id(), GL_COLOR, 0, color);
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (std::size_t i = 0; i < target.terms.size(); ++i)
        glClearNamedFramebufferfv(target.framebuffer.id(), GL_COLOR, GLint(i) + 1, zero);
    if (clear_depth) glClearNamedFramebufferfv(target.framebuffer.id(), GL_DEPTH, 0, zero);
}

Result<void> runDeferredLightingPass(const GBuffer& gbuffer, const ShaderFeatures& features,
                                     const gl::VertexArray& fullscreen, HdrTarget& target,
                                     ProgramCache& programs) {
    ShaderFeatures lighting = features;
    lighting.textures = false;  // textures were sampled by the geometry pass
    lighting.write_ids = false;
    auto program = programs.get("fullscreen.vert", "deferred_lighting.frag", lighting);
    if (!program) return std::unexpected(program.error());
    target.framebuffer.bind();
    glViewport(0, 0, gbuffer.width, gbuffer.height);
    // The triangle sits at depth 0; GL_LESS passes only where the G-buffer holds a surface.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    gbuffer.position.bind(binding::kUnitGBufferPosition);
    gbuffer.normal.bind(binding::kUnitGBufferNormal);
    gbuffer.albedo.bind(binding::kUnitGBufferAlbedo);
    if (gbuffer.emission) gbuffer.emission.bind(binding::kUnitGBufferEmission);
    (*program)->use();
    fullscreen.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    return {};
}

}  // namespace gbr
