#include "passes/forward_pass.h"

#include "passes/draw_surfaces.h"
#include "passes/geometry_pass.h"

namespace gbr {

Result<void> runForwardOpaquePass(const SceneResources& scene, const ViewSetup& view,
                                  const ShaderFeatures& features, HdrTarget& target,
                                  ProgramCache& programs) {
    ShaderFeatures forward = features;
    forward.write_ids = false;
    forward.write_terms = false;
    auto program = programs.get("geometry.vert", "forward.frag", forward);
    if (!program) return std::unexpected(program.error());
    target.framebuffer.bind();
    glViewport(0, 0, view.width, view.height);
    setReversedZDepth(true);
    glDisable(GL_BLEND);
    drawSurfaces(scene, view, **program, SurfaceSet::Opaque);  // transparency: its own pass
    return {};
}

}  // namespace gbr
