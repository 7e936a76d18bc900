#include "passes/forward_pass.h"

#include "frame/gbuffer_layout.h"
#include "passes/draw_surfaces.h"
#include "passes/frame_context.h"
#include "passes/lighting_pass.h"
#include "passes/pass_state.h"
#include "passes/shadow_pass.h"
#include "passes/target_pool.h"

namespace gbr {

void addForwardOpaquePass(PassGraph& graph, const FrameContext& frame, std::uint64_t& shaded_fragments) {
    PassDeclaration pass{
        .name = "forward-opaque",
        .reads = {resource::kOpaqueSurfaces, resource::kLights, resource::kLightReach, resource::kMaterials},
        .writes = {resource::kRadiance, kDepthAttachment},
        .creates = hdrTargetCreations(false),
        .enabled = true,
        .reason = "strategy forward: every opaque fragment loops over all lights",
    };
    pass.creates.push_back({kDepthAttachment, TextureDesc{PixelFormat::Depth32F}});
    addShadowReads(pass.reads, frame);
    pass.execute = [&frame, &shaded_fragments](PassResources& res) -> Result<void> {
        ShaderFeatures features = frame.plan.features;
        features.write_ids = false;
        features.write_terms = false;
        auto program = frame.programs->get("geometry.vert", "forward.frag", features);
        if (!program) return std::unexpected(program.error());
        bindShadowMaps(res, frame);
        auto fb = res.framebuffer({resource::kRadiance}, kDepthAttachment);
        if (!fb) return std::unexpected(fb.error());
        const gl::Framebuffer& target = **fb;
        target.bind();
        // State first: clears obey the depth mask.
        applyPassState({.depth_test = true, .depth_func = GL_GREATER, .depth_write = true,
                        .viewport_width = res.width(), .viewport_height = res.height()});
        const glm::vec3 bg(frame.image.background);
        const float background[4] = {bg.r, bg.g, bg.b, 0.0f};
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, background);
        glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, zero);  // reversed-Z: 0 is far
        // Every fragment that passes the depth test runs the shader over every light (early
        // depth test: the shader writes no depth), so the samples passed are the shaded ones.
        GLuint query = 0;
        glCreateQueries(GL_SAMPLES_PASSED, 1, &query);
        glBeginQuery(GL_SAMPLES_PASSED, query);
        drawSurfaces(*frame.resources, frame.view, **program, SurfaceSet::Opaque);
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint64 samples = 0;
        glGetQueryObjectui64v(query, GL_QUERY_RESULT, &samples);
        glDeleteQueries(1, &query);
        shaded_fragments = samples;
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
