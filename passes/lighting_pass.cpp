#include "passes/lighting_pass.h"

#include "frame/gbuffer_layout.h"
#include "passes/frame_context.h"
#include "passes/bindings.h"
#include "passes/draw_fullscreen.h"
#include "passes/pass_state.h"
#include "passes/shadow_pass.h"
#include "passes/target_pool.h"

#include <stdexcept>

namespace gbr {

std::vector<ResourceCreation> hdrTargetCreations(bool with_terms) {
    std::vector<ResourceCreation> out = {{resource::kRadiance, TextureDesc{PixelFormat::RGBA32F}}};
    if (with_terms)
        out.push_back({resource::kTerms,
                       TextureDesc{.format = PixelFormat::RGBA32F, .kind = TextureKind::Texture2DArray,
                                   .layers = kTermLayers},
                       true});
    return out;
}

bool lightingEncodesDisplay(const FrameContext& frame) {
    const auto& display = frame.options.display;
    const LightingStrategy s = frame.plan.strategy;
    const bool one_fullscreen_pass = s == LightingStrategy::DeferredNaive || s == LightingStrategy::Clustered ||
                                     (s == LightingStrategy::Tiled && !tiledLightingOnTheGpu(frame));
    return display && display->view == DisplayView::Final && one_fullscreen_pass && !frame.options.dump &&
           !frame.options.disable_skips && frame.plan.transparent_draws == 0 && !frame.image.outline.has_value();
}

std::vector<GBufferAttachment> lightingAttachments(const FrameContext& frame) {
    return gbufferLayout(frame.plan.layout)
        .present(frame.plan.features.write_ids, frame.plan.features.emissive_textures);
}

std::vector<std::string> lightingReads(const FrameContext& frame) {
    std::vector<std::string> reads;
    for (const GBufferAttachment& a : lightingAttachments(frame))
        if (a.unit >= 0 || a.location < 0) reads.push_back(a.resource());  // sampled, or the depth
    reads.insert(reads.end(), {resource::kLights, resource::kLightReach, resource::kMaterials});
    addShadowReads(reads, frame);
    return reads;
}

PassDeclaration lightingPassDeclaration(const FrameContext& frame, std::string reason) {
    const bool terms = frame.options.dump;
    PassDeclaration pass{
        .name = "lighting",
        .reads = lightingReads(frame),
        .writes = {resource::kRadiance},
        .creates = hdrTargetCreations(terms),
        .enabled = true,
        .reason = std::move(reason),
    };
    if (terms) pass.writes.push_back(resource::kTerms);
    return pass;
}

void addDeferredLightingPass(PassGraph& graph, const FrameContext& frame, unsigned light_lists, bool local_lights,
                             const LightCullingResult* culling) {
    if (light_lists > 0 && !culling) throw std::logic_error("lighting pass: light lists without their culling pass");
    const auto present = lightingAttachments(frame);
    const bool terms = frame.options.dump;
    const bool encode_display = local_lights && lightingEncodesDisplay(frame);
    const std::size_t lights = frame.plan.lights.lights.size();
    const std::size_t directional = frame.plan.lights.unboundedEnd();
    const std::string what =
        !local_lights ? "ambient, emission and " + std::to_string(directional) + " directional light" +
                            (directional == 1 ? "" : "s") + " at every pixel (point and spot lights by their volumes)"
        : light_lists == 0 ? "every pixel loops over all " + std::to_string(lights) + " light" + (lights == 1 ? "" : "s")
                           : std::string("every pixel loops over its ") + (light_lists == 1 ? "tile's" : "cluster's") +
                                 " list";
    PassDeclaration pass = lightingPassDeclaration(
        frame, "strategy " + std::string(strategyName(frame.plan.strategy)) + ": " + what +
                   ", background pixels not lit" +
                   (encode_display ? "; writes the display image (exposure, tonemap, sRGB) itself" : ""));
    if (light_lists > 0) {
        pass.reads.push_back(resource::kCulledLightCells);
        pass.reads.push_back(resource::kCulledLightIndices);
    }
    if (encode_display) {
        // The radiance stays declared for the passes after lighting, which do not run here:
        // created only if read, it is never allocated.
        pass.writes.push_back(resource::kDisplayColor);
        pass.creates.front().only_if_read = true;
        pass.creates.push_back({resource::kDisplayColor, TextureDesc{PixelFormat::RGBA8}});
    }
    pass.execute = [&frame, present, terms, encode_display, light_lists, local_lights,
                    culling](PassResources& res) -> Result<void> {
        ShaderFeatures features = frame.plan.features;
        if (!local_lights)  // the light volumes evaluate every positioned kind
            for (const LightKind& kind : kLightKinds)
                if (kind.positioned) features.*lightKindFlag(kind.type) = false;
        features.light_lists = light_lists;
        features.tile_size = light_lists > 0 ? unsigned(frame.options.tile_size) : 0u;
        // A pixel of a culled strategy loops over its cell's list (and the directional lights).
        if (light_lists > 0)
            features.long_light_loops = culling->stats.max_list + frame.plan.lights.unboundedEnd() >
                                            kPlainLightLoopLimit || frame.options.disable_skips;
        features.textures = false;  // textures were sampled by the geometry pass
        features.write_ids = false;
        features.write_terms = terms && res.has(resource::kTerms);
        features.encode_display = encode_display;
        auto program = frame.programs->get("fullscreen.vert", "deferred_lighting.frag", features);
        if (!program) return std::unexpected(program.error());
        bindShadowMaps(res, frame);
        std::vector<std::string> colors = {encode_display ? resource::kDisplayColor : resource::kRadiance};
        if (features.write_terms) colors.push_back(resource::kTerms);
        // No depth attachment: the G-buffer decode samples the depth (coverage, and the compact
        // layout's positions), and sampling an attached texture is a feedback loop.
        auto fb = res.framebuffer(colors);
        if (!fb) return std::unexpected(fb.error());
        const gl::Framebuffer& target = **fb;
        target.bind();
        const glm::vec3 bg(frame.image.background);
        const float background[4] = {bg.r, bg.g, bg.b, 0.0f};
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        // The display image needs no clear: its shader encodes the background itself, as the
        // tonemap pass encodes the radiance target's cleared texels.
        if (!encode_display) glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, background);
        if (features.write_terms)
            for (int i = 0; i < kTermLayers; ++i) glClearNamedFramebufferfv(target.id(), GL_COLOR, 1 + i, zero);
        // Pixels without geometry are discarded by readGBuffer (depth 0: never lit).
        applyPassState({.viewport_width = res.width(), .viewport_height = res.height()});
        for (const GBufferAttachment& a : present)
            if (a.unit >= 0) res.texture(a.resource()).bind(GLuint(a.unit));
        const gl::Program& p = **program;
        if (encode_display) {
            p.set("u_exposure", float(frame.image.exposure));
            p.set("u_tonemap", int(frame.image.tonemap));
        }
        if (light_lists > 0) {
            const LightCullingResult& lists = *culling;  // the lists are bound as declared tables
            p.set("u_tile_count", glm::uvec2(unsigned(lists.tiles_x), unsigned(lists.tiles_y)));
            if (light_lists == 2) {
                p.set("u_slices", lists.slices);
                p.set("u_slice_scale", float(lists.slice_scale));
                p.set("u_slice_bias", float(lists.slice_bias));
            }
        }
        drawFullscreen(p, *frame.fullscreen);
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
