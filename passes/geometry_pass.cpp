#include "passes/geometry_pass.h"

#include "passes/draw_surfaces.h"

namespace gbr {

void setReversedZDepth(bool write) {
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(write ? GL_TRUE : GL_FALSE);
}

Result<void> runGeometryPass(const GeometryPassInput& in, GBuffer& target, ProgramCache& programs) {
    ShaderFeatures features = in.features;
    features.write_terms = false;  // the lighting pass writes those
    auto program = programs.get("geometry.vert", "geometry.frag", features);
    if (!program) return std::unexpected(program.error());
    target.framebuffer.bind();
    glViewport(0, 0, target.width, target.height);
    setReversedZDepth(true);
    glDisable(GL_BLEND);
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const GLuint zero_ids[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(target.framebuffer.id(), GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(target.framebuffer.id(), GL_COLOR, 1, zero);
    glClearNamedFramebufferfv(target.framebuffer.id(), GL_COLOR, 2, zero);
    if (target.ids) glClearNamedFramebufferuiv(target.framebuffer.id(), GL_COLOR, 3, zero_ids);
    if (target.emission) glClearNamedFramebufferfv(target.framebuffer.id(), GL_COLOR, 4, zero);
    glClearNamedFramebufferfv(target.framebuffer.id(), GL_DEPTH, 0, zero);
    drawSurfaces(in.scene, in.view, **program, SurfaceSet::Opaque);  // transparency: its own pass
    return {};
}

}  // namespace gbr
