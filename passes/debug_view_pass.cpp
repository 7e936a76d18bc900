#include "passes/debug_view_pass.h"

#include "passes/display_target.h"
#include "passes/draw_fullscreen.h"
#include "passes/frame_context.h"
#include "passes/lighting_strategies.h"
#include "passes/target_pool.h"

#include <algorithm>

namespace gbr {

namespace {

struct ViewSource {
    std::string resource;
    int layer;  // of hdr.terms
};

// The terms are read in the version the strategy leaves (the light volumes add into them).
ViewSource sourceOf(DisplayView view, LightingStrategy strategy) {
    const std::string terms = litTerms(strategy);
    switch (view) {
        case DisplayView::Albedo: return {resource::kDecodedAlbedo, 0};
        case DisplayView::Normals: return {resource::kDecodedNormal, 0};
        case DisplayView::Positions:
        case DisplayView::Depth: return {resource::kDecodedPosition, 0};
        case DisplayView::Ambient: return {terms, 0};
        case DisplayView::Diffuse: return {terms, 1};
        case DisplayView::Specular: return {terms, 2};
        case DisplayView::LightCount:
        case DisplayView::Shadowed: return {terms, 4};  // x: lights evaluated, y: shadowed
        case DisplayView::Final: break;
    }
    return {resource::kFinalRadiance, 0};
}

}  // namespace

void addDebugViewPass(PassGraph& graph, const FrameContext& frame) {
    const auto& display = frame.options.display;
    const DisplayView view = display ? display->view : DisplayView::Final;
    const bool deferred = strategyUsesGBuffer(frame.plan.strategy);
    const ViewSource source = sourceOf(view, frame.plan.strategy);
    std::string reason = std::string("view ") + displayViewName(view) + " from " + source.resource;
    if (!display) reason = "no window to present to";
    else if (view == DisplayView::Final) reason = "the final image is shown";
    else if (!deferred) reason = std::string("strategy ") + strategyName(frame.plan.strategy) + " has no G-buffer";
    PassDeclaration pass{
        .name = "debug-view",
        .reads = {source.resource},
        .writes = {resource::kDisplayColor},
        .creates = {{resource::kDisplayColor, TextureDesc{PixelFormat::RGBA8}}},
        .enabled = display && view != DisplayView::Final && deferred,
        .reason = reason,
    };
    pass.execute = [&frame, view, source](PassResources& res) -> Result<void> {
        auto program = beginDisplayPass(res, frame, "debug_view.frag", res.texture(source.resource, source.layer));
        if (!program) return std::unexpected(program.error());
        const int w = res.width(), h = res.height();
        const DisplayMapping& m = frame.options.display->mapping;
        const gl::Program& p = **program;
        p.set("u_view", int(view));
        p.set("u_exposure", float(frame.image.exposure));
        p.set("u_tonemap", int(frame.image.tonemap));
        p.set("u_box_min", glm::vec4(glm::vec3(m.box_min), 0.0f));
        p.set("u_box_extent", glm::vec4(glm::vec3(m.box_max - m.box_min), 0.0f));
        p.set("u_depth_range", glm::vec4(float(m.depth_near), float(m.depth_far), 0.0f, 0.0f));
        // The shadowed view's ramp ends at the frame's maps: no pixel has more occluding lights.
        const double scale = view == DisplayView::Shadowed ? double(frame.plan.shadow_maps.maps.size()) : m.light_scale;
        p.set("u_light_scale", float(std::max(1.0, scale)));
        const bool heatmap = view == DisplayView::LightCount || view == DisplayView::Shadowed;
        p.set("u_legend", heatmap && w >= kLegendMinWidth && h >= kLegendMinHeight ? 1 : 0);
        p.set("u_size", glm::vec4(float(w), float(h), 0.0f, 0.0f));
        p.set("u_legend_box", glm::vec4(float(kLegendHeight), float(kLegendMargin), float(kLegendBarBottom),
                                        float(kLegendBarHeight)));
        p.set("u_label_bottom", float(kLegendLabelBottom));
        drawFullscreen(p, *frame.fullscreen);
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace gbr
