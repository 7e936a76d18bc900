#include "passes/outline_pass.h"

#include "passes/bindings.h"

#include <algorithm>
#include <cmath>

namespace gbr {

int outlineWidthPixels(double width_px) {
    return std::clamp(int(std::lround(width_px)), 1, kMaxOutlineWidthPx);
}

Result<void> runOutlinePass(const OutlinePassInput& in, HdrTarget& target, ProgramCache& programs) {
    auto program = programs.get("fullscreen.vert", "outline.frag", ShaderFeatures{});
    if (!program) return std::unexpected(program.error());
    // The HDR framebuffer has the G-buffer depth attached, which this pass samples: drawing
    // there would be a feedback loop, so the radiance gets a framebuffer of its own.
    const gl::Framebuffer output = gl::Framebuffer::create("outline target (hdr radiance)");
    output.attachColor(0, target.color);
    output.setDrawBuffers(1);
    if (auto ok = output.checkComplete("outline target"); !ok) return std::unexpected(ok.error());
    output.bind();
    glViewport(0, 0, in.gbuffer.width, in.gbuffer.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    in.gbuffer.depth.bind(binding::kUnitGBufferDepth);
    in.gbuffer.normal.bind(binding::kUnitGBufferNormal);
    const gl::Program& p = **program;
    p.set("u_outline_color", glm::vec4(glm::vec3(in.outline.color), 1.0f));
    p.set("u_outline_width", outlineWidthPixels(in.outline.width_px));
    p.set("u_depth_threshold", float(kOutlineDepthThreshold));
    p.set("u_crease_cos", float(std::cos(kOutlineCreaseDegrees * 3.14159265358979323846 / 180.0)));
    p.use();
    in.fullscreen.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    return {};
}

}  // namespace gbr
