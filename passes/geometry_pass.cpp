#include "passes/geometry_pass.h"

#include "frame/gbuffer_layout.h"
#include "passes/draw_surfaces.h"
#include "passes/frame_context.h"
#include "passes/pass_state.h"
#include "passes/target_pool.h"

namespace gbr {

void addGeometryPass(PassGraph& graph, const FrameContext& frame) {
    const bool deferred = strategyUsesGBuffer(frame.plan.strategy);
    const GBufferLayout& layout = gbufferLayout(frame.plan.layout);
    const auto present = layout.present(frame.plan.features.write_ids, frame.plan.features.emissive_textures);
    PassDeclaration pass{
        .name = "geometry",
        .reads = {resource::kOpaqueSurfaces, resource::kMaterials},
        .enabled = deferred,
        .reason = deferred ? "opaque and alpha-masked surfaces into the " + std::string(gbufferLayoutName(layout.kind)) +
                                 " G-buffer"
                           : "strategy forward has no G-buffer",
    };
    for (const GBufferAttachment& a : present) {
        pass.writes.push_back(a.resource());
        pass.creates.push_back({a.resource(), TextureDesc{a.format}, a.presence == AttachmentPresence::WithIds});
    }
    pass.execute = [&frame, declared = present](PassResources& res) -> Result<void> {
        // The ids are created only if read: a frame that keeps the other dump layers but
        // reads no ids (the viewer's debug views) has none allocated.
        std::vector<GBufferAttachment> allocated;
        for (const GBufferAttachment& a : declared)
            if (res.has(a.resource())) allocated.push_back(a);
        ShaderFeatures features = frame.plan.features;
        features.write_terms = false;  // the lighting pass writes those
        auto program = frame.programs->get("geometry.vert", "geometry.frag", features);
        if (!program) return std::unexpected(program.error());
        // Colour attachment i is the layout's location i; a location without an attachment
        // this frame (ids, emission) gets an unused placeholder slot, so locations stay fixed.
        std::vector<std::string> colors;
        std::string depth;
        for (const GBufferAttachment& a : allocated) {
            if (a.location < 0) depth = a.resource();
            else colors.push_back(a.resource());
        }
        auto fb = res.framebuffer(colors, depth);
        if (!fb) return std::unexpected(fb.error());
        const gl::Framebuffer& target = **fb;
        // Draw buffer i must be the output at location i: map by location.
        std::vector<GLenum> draw(8, GL_NONE);
        int max_location = -1;
        int attachment = 0;
        for (const GBufferAttachment& a : allocated) {
            if (a.location < 0) continue;
            draw[std::size_t(a.location)] = GL_COLOR_ATTACHMENT0 + GLenum(attachment++);
            max_location = std::max(max_location, a.location);
        }
        glNamedFramebufferDrawBuffers(target.id(), GLsizei(max_location + 1), draw.data());
        target.bind();
        applyPassState({.depth_test = true, .depth_func = GL_GREATER, .depth_write = true,
                        .viewport_width = res.width(), .viewport_height = res.height()});
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        const GLuint zero_ids[4] = {0, 0, 0, 0};
        for (const GBufferAttachment& a : allocated) {
            if (a.location < 0) continue;
            if (isIntegerFormat(a.format)) glClearNamedFramebufferuiv(target.id(), GL_COLOR, a.location, zero_ids);
            else glClearNamedFramebufferfv(target.id(), GL_COLOR, a.location, zero);
        }
        glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, zero);  // reversed-Z: 0 is far
        drawSurfaces(*frame.resources, frame.view, **program, SurfaceSet::Opaque);
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
