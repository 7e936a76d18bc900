#include "render/renderer.h"

#include "frame/scene_box.h"
#include "frame/shading_origin.h"
#include "frame/view.h"
#include "gl/debug_output.h"
#include "passes/frame_context.h"
#include "passes/frame_graph.h"
#include "passes/frame_tables.h"

#include <algorithm>
#include <chrono>

namespace gbr {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

LightList frameLights(const FrameInput& input, const ViewSetup& view, const RenderOptions& options) {
    // disable_skips keeps out-of-view lights (a frustum without planes culls nothing) and
    // zero-intensity ones, so tests can show that dropping them changes no pixel.
    const ViewFrustum frustum = options.disable_skips ? ViewFrustum{} : frustumFromProjection(view.projection);
    const std::vector<Light> lights(input.lights.begin(), input.lights.end());
    return buildLightList(lights, view.view, frustum, options.cutoff, options.disable_skips,
                          view.shading_origin);
}

// The plan and the compiled graph of one frame; `context` gets the GL members from the caller.
struct PlannedFrame {
    ViewSetup view;
    FramePlan plan;
};

PlannedFrame decide(const Scene& scene, std::span<const Box> mesh_bounds, const FrameInput& input,
                    const RenderOptions& options) {
    PlannedFrame f;
    f.view = makeViewSetup(input.camera, input.image.width, input.image.height);
    f.view.shading_origin = chooseShadingOrigin(scene, mesh_bounds, f.view);
    f.plan = decideFrame(scene, options, frameLights(input, f.view, options));
    if (!f.plan.shadow_casters.empty()) {
        // The box is needed only by directional maps; it walks every vertex.
        const bool directional = std::any_of(input.lights.begin(), input.lights.end(), [](const Light& l) {
            return l.shadow.casts && l.type == LightType::Directional;
        });
        planFrameShadows(f.plan, input.lights, f.view, directional ? sceneBox(scene) : SceneBox{},
                         options.shadow_budget_bytes);
    }
    return f;
}

// The layout must hold every material index the scene can write (compact keeps 16 bits).
Result<void> checkLayoutFits(const Scene& scene, const RenderOptions& options) {
    const GBufferLayout& layout = gbufferLayout(options.gbuffer);
    if (layout.max_materials == 0 || scene.materials.size() <= layout.max_materials) return {};
    return badInput("--gbuffer " + std::string(gbufferLayoutName(layout.kind)) + " stores material indices below " +
                    std::to_string(layout.max_materials) + ", but the scene has " +
                    std::to_string(scene.materials.size()) + " materials: use --gbuffer full");
}

Result<PassGraph> compileInto(FramePlan& plan, const FrameContext& context, const FrameOutputs& outputs) {
    auto graph = buildFrameGraph(context, outputs);
    if (!graph) return std::unexpected(graph.error());
    recordGraph(plan, *graph, context.view.width, context.view.height);
    if (context.image.outline && !graph->runs("outline"))
        plan.warnings.push_back("the outline needs a deferred lighting strategy (it reads the "
                                "G-buffer's depth and normals); strategy " +
                                std::string(strategyName(plan.strategy)) + " draws none");
    return graph;
}

}  // namespace

FrameInput frameInputOf(const Scene& scene) { return {scene.camera, scene.image, scene.lights}; }

GlInfo queryGlInfo(const std::string& backend) {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return {backend, str(GL_VERSION), str(GL_RENDERER), str(GL_VENDOR)};
}

Renderer::Renderer() : fullscreen_(gl::VertexArray::create("fullscreen (no attributes)")) {}

Result<FramePlan> Renderer::plan(const Scene& scene, const RenderOptions& options) {
    if (auto fits = checkLayoutFits(scene, options); !fits) return std::unexpected(fits.error());
    const FrameInput input = frameInputOf(scene);
    PlannedFrame f = decide(scene, meshBounds(scene), input, options);
    const FrameContext context{scene, f.view, input.image, f.plan, options};
    // Planning runs no pass: the outputs only have to outlive the graph.
    FrameResult unused;
    LightCullingResult unused_culling;
    auto graph = compileInto(f.plan, context, {unused, unused_culling, unused.forward_fragments, unused.shadows});
    if (!graph) return std::unexpected(graph.error());
    return std::move(f.plan);
}

Result<void> Renderer::setScene(const Scene& scene) {
    const auto start = Clock::now();
    resources_.reset();  // release the previous scene's objects before uploading the next
    shadow_cache_.clear();  // new geometry: every shadow map is drawn again
    scene_ = nullptr;
    auto uploaded = SceneResources::upload(scene);
    if (!uploaded) return std::unexpected(uploaded.error());
    glFinish();  // the upload's cost is the upload's, not the first frame's
    resources_ = std::move(*uploaded);
    mesh_bounds_ = meshBounds(scene);
    scene_ = &scene;
    upload_ms_ = msSince(start);
    return {};
}

Result<FrameResult> Renderer::render(const Scene& scene, const RenderOptions& options) {
    if (auto ok = setScene(scene); !ok) return std::unexpected(ok.error());
    auto frame = renderFrame(frameInputOf(scene), options);
    if (frame) frame->upload_ms = upload_ms_;
    return frame;
}

Result<FrameResult> Renderer::renderFrame(const FrameInput& input, const RenderOptions& options) {
    if (!scene_ || !resources_) return runtimeError("internal: renderFrame without a scene (call setScene)");
    const auto frame_start = Clock::now();
    const Scene& scene = *scene_;
    if (auto fits = checkLayoutFits(scene, options); !fits) return std::unexpected(fits.error());
    PlannedFrame f = decide(scene, mesh_bounds_, input, options);
    // A window's debug view falls back to the final image instead (passes/tonemap_pass.h).
    if (options.dump && !options.display && !strategyUsesGBuffer(f.plan.strategy))
        return badInput("a G-buffer dump needs a deferred lighting strategy, not forward");

    FrameResult result;
    const FrameContext context{scene,      f.view,       input.image, f.plan,        options,
                               &*resources_, &programs_, &fullscreen_, &shadow_cache_};
    auto graph = compileInto(f.plan, context, {result, culling_, result.forward_fragments, result.shadows});
    if (!graph) return std::unexpected(graph.error());
    if (auto ok = pool_.allocate(*graph, input.image.width, input.image.height); !ok)
        return std::unexpected(ok.error());
    result.target_bytes = pool_.allocatedBytes();
    frame_buffers_.update(f.plan.lights, f.view, scene.ambient, scene.environment, input.image.background,
                          options.cutoff, f.plan.shadow_maps);
    frame_buffers_.bind(*resources_, pool_);
    pool_.importTable(resource::kLightCells, light_lists_.cells);
    pool_.importTable(resource::kLightIndices, light_lists_.indices);

    // Every pass the graph kept, in order, each timed with a wall clock around glFinish: GL
    // timer queries are meaningless on software rasterisers (PLATFORM.md).
    const auto running = std::size_t(std::count_if(graph->passes().begin(), graph->passes().end(),
                                                   [](const GraphPass& p) { return p.runs; }));
    std::size_t index = 0;
    for (const GraphPass& pass : graph->passes()) {
        if (!pass.runs) continue;
        if (pass_observer_) pass_observer_(pass.declaration.name, index++, running);
        const auto start = Clock::now();
        PassResources resources(pool_, pass.declaration, &*graph);
        bindDeclaredTables(resources);
        auto ok = pass.declaration.execute(resources);
        glFinish();
        result.timings.push_back({pass.declaration.name, msSince(start)});
        if (!ok) return std::unexpected(ok.error());
        for (const std::string& w : pass.declaration.writes)  // persistent writes hold this frame's contents
            pool_.markWritten(graph->physicalName(w));
    }
    if (const char* error = gl::takeGlError(); *error)
        return runtimeError(std::string("OpenGL error during the frame: ") + error);

    if (const std::size_t saturated = countSaturatedFloats(result.radiance.pixels); saturated > 0)
        f.plan.warnings.push_back(std::to_string(saturated) +
                                  " radiance values overflowed 32-bit float and were saturated "
                                  "at its largest finite value");
    for (std::size_t i = 0; i < result.radiance.pixels.size(); i += 4)
        if (result.radiance.pixels[i + 3] > 0.0f) ++result.covered_pixels;
    // Measured, not computed: the lighting shaders count what they evaluated; forward's
    // occlusion query counts the fragments it shaded, each over every light.
    result.pixel_light_pairs = f.plan.strategy == LightingStrategy::Forward
                                   ? result.forward_fragments * f.plan.lights.lights.size()
                                   : frame_buffers_.evaluatedPairs();
    if (f.plan.strategy == LightingStrategy::Tiled || f.plan.strategy == LightingStrategy::Clustered) {
        result.culling = culling_.stats;
        result.oracle_pairs = culling_.stats.oracle_pairs;
        result.oracle_counted = culling_.stats.oracle_counted;
    }
    result.plan = std::move(f.plan);
    result.total_ms = msSince(frame_start);
    return result;
}

}  // namespace gbr
