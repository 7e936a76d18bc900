#include "passes/shadow_pass.h"

#include "passes/bindings.h"
#include "passes/draw_surfaces.h"
#include "passes/pass_state.h"

#include <algorithm>
#include <limits>

namespace gbr {

void addShadowReads(std::vector<std::string>& reads, const FrameContext& frame) {
    if (frame.plan.shadow_maps.empty()) return;
    reads.push_back(resource::kShadowRecords);
    reads.push_back(resource::kShadowMaps);
}

void bindShadowMaps(const PassResources& res, const FrameContext& frame) {
    if (!frame.plan.shadow_maps.empty() && res.declaresPhysical(resource::kShadowMaps))
        res.wholeTexture(resource::kShadowMaps).bind(binding::kUnitShadowMaps);
    else
        glBindTextureUnit(binding::kUnitShadowMaps, 0);
}

void addShadowPass(PassGraph& graph, const FrameContext& frame, ShadowPassStats& stats) {
    const ShadowPlan& plan = frame.plan.shadow_maps;
    const bool any = !plan.empty();
    // A skipped pass still declares what it would make (1 x 1: never allocated).
    const int side = std::max(plan.array_size, 1);
    const int layers = std::max(int(plan.layers.size()), 1);
    std::string what;
    if (any) {
        what = std::to_string(plan.maps.size()) + " light" + (plan.maps.size() == 1 ? "'s" : "s'") + " maps, " +
               std::to_string(plan.layers.size()) + " view" + (plan.layers.size() == 1 ? "" : "s") +
               " of the opaque and alpha-masked surfaces (distances from the light)";
    }
    PassDeclaration pass{
        .name = "shadow-maps",
        .reads = {resource::kOpaqueSurfaces, resource::kMaterials},
        .writes = {resource::kShadowMaps, resource::kShadowDepth},
        .creates = {{resource::kShadowMaps,
                     TextureDesc{.format = PixelFormat::R32F, .width = side, .height = side,
                                 .kind = TextureKind::Texture2DArray, .layers = layers,
                                 .lifetime = Lifetime::Persistent}},
                    {resource::kShadowDepth, TextureDesc{.format = PixelFormat::Depth32F, .width = side, .height = side}}},
        .enabled = any,
        .reason = any                                   ? what
                  : frame.plan.shadow_casters.empty()   ? "no light casts a shadow"
                  : !frame.plan.shadow_maps.cuts.empty() ? "no shadow map fits --shadow-budget " +
                                                               std::to_string(plan.budget_bytes >> 20) + " MB"
                                                         : "no shadow-casting light is kept (all outside the view)",
    };
    pass.execute = [&frame, &stats](PassResources& res) -> Result<void> {
        const ShadowPlan& maps = frame.plan.shadow_maps;
        // The array's texels are an earlier frame's unless it was (re)allocated since.
        std::vector<ShadowMapLayer>& drawn = frame.shadow_cache->drawn;
        if (!res.contentsValid(resource::kShadowMaps)) drawn.clear();
        std::vector<bool> draw(maps.layers.size());
        for (std::size_t layer = 0; layer < maps.layers.size(); ++layer)
            draw[layer] = layer >= drawn.size() || !sameShadowView(drawn[layer], maps.layers[layer]);
        stats = {};
        for (const ShadowMap& m : maps.maps) {
            bool redrawn = false;
            for (int l = m.first_layer; l < m.first_layer + m.layers; ++l) redrawn = redrawn || draw[std::size_t(l)];
            stats.maps_rendered += redrawn;
        }
        drawn.resize(maps.layers.size());
        ShaderFeatures features = frame.plan.features;
        features.write_ids = false;
        features.write_terms = false;
        auto program = frame.programs->get("geometry.vert", "shadow_map.frag", features);
        if (!program) return std::unexpected(program.error());
        const gl::Program& p = **program;
        // The array is drawn into here: no unit may still hold it from a lighting pass.
        glBindTextureUnit(binding::kUnitShadowMaps, 0);
        // Beyond every stored distance: a texel no surface covers never shadows.
        const float farthest[4] = {std::numeric_limits<float>::max(), 0.0f, 0.0f, 0.0f};
        const float far_depth = 0.0f;  // reversed-Z
        for (std::size_t layer = 0; layer < maps.layers.size(); ++layer) {
            if (!draw[layer]) continue;
            const ShadowMapLayer& l = maps.layers[layer];
            auto fb = res.framebuffer({AttachmentRef(resource::kShadowMaps, int(layer))},
                                      AttachmentRef(resource::kShadowDepth));
            if (!fb) return std::unexpected(fb.error());
            const gl::Framebuffer& target = **fb;
            target.bind();
            applyPassState({.depth_test = true, .depth_func = GL_GREATER, .depth_write = true,
                            .viewport_width = l.size, .viewport_height = l.size});
            glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, farthest);
            glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, &far_depth);
            p.use();
            p.set("u_shadow_axial", l.axial ? 1 : 0);
            drawSurfaces(*frame.resources, l.view, p, SurfaceSet::Opaque, FaceCulling::None);
            drawn[layer] = l;
            ++stats.layers_rendered;
        }
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
