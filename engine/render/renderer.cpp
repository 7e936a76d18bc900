#include "render/renderer.h"

#include "gl/debug_output.h"
#include "passes/forward_pass.h"
#include "passes/frame_resources.h"
#include "passes/gbuffer.h"
#include "passes/geometry_pass.h"
#include "passes/lighting_pass.h"
#include "passes/outline_pass.h"
#include "passes/scene_resources.h"
#include "passes/transparency_pass.h"
#include "render/view.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>

namespace gbr {

namespace {

using Clock = std::chrono::steady_clock;

// Times one pass with a wall clock around glFinish: GL timer queries are meaningless on
// software rasterisers (PLATFORM.md), and passes are few per frame.
class PassTimer {
public:
    explicit PassTimer(std::vector<PassTiming>& out) : out_(out) {}
    template <class F>
    Result<void> run(const char* name, F&& work) {
        const auto start = Clock::now();
        auto ok = work();
        glFinish();
        out_.push_back({name, std::chrono::duration<double, std::milli>(Clock::now() - start).count()});
        return ok;
    }

private:
    std::vector<PassTiming>& out_;
};

// GL rows are bottom-up; every gbr output is top-down.
template <class T>
std::vector<T> readRowsTopDown(GLuint framebuffer, GLenum attachment, int width, int height,
                               GLenum format, GLenum type, int components) {
    std::vector<T> bottom_up(std::size_t(width) * height * components);
    glNamedFramebufferReadBuffer(framebuffer, attachment);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, format, type, bottom_up.data());
    std::vector<T> top_down(bottom_up.size());
    const std::size_t row = std::size_t(width) * components;
    for (int y = 0; y < height; ++y)
        std::memcpy(&top_down[std::size_t(y) * row], &bottom_up[std::size_t(height - 1 - y) * row],
                    row * sizeof(T));
    return top_down;
}

}  // namespace

GlInfo queryGlInfo(const std::string& backend) {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return {backend, str(GL_VERSION), str(GL_RENDERER), str(GL_VENDOR)};
}

Renderer::Renderer() : fullscreen_(gl::VertexArray::create("fullscreen (no attributes)")) {}

FramePlan Renderer::plan(const Scene& scene, const RenderOptions& options) {
    const ViewSetup view = makeViewSetup(scene.camera, scene.image.width, scene.image.height);
    // disable_skips keeps out-of-view lights (a frustum without planes culls nothing) and
    // zero-intensity ones, so tests can show that dropping them changes no pixel.
    const ViewFrustum frustum = options.disable_skips ? ViewFrustum{} : frustumFromProjection(view.projection);
    LightList lights = buildLightList(scene.lights, view.view, frustum, options.cutoff,
                                      options.disable_skips);
    return planFrame(scene, options, std::move(lights));
}

Result<FrameResult> Renderer::render(const Scene& scene, const RenderOptions& options) {
    const auto frame_start = Clock::now();
    const int width = scene.image.width;
    const int height = scene.image.height;
    FrameResult result;
    result.plan = plan(scene, options);
    const FramePlan& plan = result.plan;
    const ViewSetup view = makeViewSetup(scene.camera, width, height);

    auto resources = SceneResources::upload(scene);
    if (!resources) return std::unexpected(resources.error());
    const FrameResources frame = FrameResources::upload(plan.lights, view, scene, options.cutoff);
    frame.bind(*resources);

    const bool deferred = plan.strategy != LightingStrategy::Forward;
    PassTimer timer(result.timings);
    GBuffer gbuffer;
    if (deferred) {
        auto created = createGBuffer(width, height, plan.features.write_ids,
                                     plan.features.emissive_textures);
        if (!created) return std::unexpected(created.error());
        gbuffer = std::move(*created);
    }
    if (options.dump && !deferred)
        return badInput("a G-buffer dump needs a deferred lighting strategy, not forward");
    auto hdr = createHdrTarget(width, height, deferred ? &gbuffer.depth : nullptr, options.dump);
    if (!hdr) return std::unexpected(hdr.error());
    const glm::vec3 background(scene.image.background);

    // The chain is the plan's: every pass the graph kept, in order. Each entry binds a
    // pass to its inputs; a pass the plan skipped is never called.
    struct PassExecution {
        const char* name;
        std::function<Result<void>()> run;
    };
    const PassExecution executions[] = {
        {"geometry", [&] { return runGeometryPass({*resources, view, plan.features}, gbuffer, programs_); }},
        {"lighting", [&] {
             clearHdrTarget(*hdr, background, false);
             return runDeferredLightingPass(gbuffer, plan.features, fullscreen_, *hdr, programs_);
         }},
        {"forward-opaque", [&] {
             clearHdrTarget(*hdr, background, true);
             return runForwardOpaquePass(*resources, view, plan.features, *hdr, programs_);
         }},
        {"transparency", [&]() -> Result<void> {
             auto drawn = runTransparencyPass({scene, *resources, view, plan.features}, *hdr, programs_);
             if (!drawn) return std::unexpected(drawn.error());
             return {};
         }},
        {"outline", [&] { return runOutlinePass({gbuffer, *scene.image.outline, fullscreen_}, *hdr, programs_); }},
    };
    Result<void> ok;
    for (const PlannedPass& pass : plan.passes) {
        if (!pass.runs || !ok) continue;
        const auto it = std::find_if(std::begin(executions), std::end(executions),
                                     [&](const PassExecution& e) { return pass.name == e.name; });
        // The tonemap runs on the CPU when the PNG is written, not here.
        if (it == std::end(executions)) continue;
        ok = timer.run(it->name, it->run);
    }
    if (!ok) return std::unexpected(ok.error());

    const auto readback_start = Clock::now();
    result.radiance.width = width;
    result.radiance.height = height;
    result.radiance.pixels = readRowsTopDown<float>(hdr->framebuffer.id(), GL_COLOR_ATTACHMENT0,
                                                    width, height, GL_RGBA, GL_FLOAT, 4);
    if (options.dump) {
        auto read4 = [&](GLuint framebuffer, int attachment) {
            return readRowsTopDown<float>(framebuffer, GL_COLOR_ATTACHMENT0 + GLenum(attachment),
                                          width, height, GL_RGBA, GL_FLOAT, 4);
        };
        DumpBuffers d;
        d.position = read4(gbuffer.framebuffer.id(), 0);
        d.normal = read4(gbuffer.framebuffer.id(), 1);
        d.albedo = read4(gbuffer.framebuffer.id(), 2);
        d.ambient = read4(hdr->framebuffer.id(), 1);
        d.diffuse = read4(hdr->framebuffer.id(), 2);
        d.specular = read4(hdr->framebuffer.id(), 3);
        d.emission = read4(hdr->framebuffer.id(), 4);
        d.light_count = read4(hdr->framebuffer.id(), 5);
        result.dump = std::move(d);
    }
    if ((options.write_ids || options.dump) && deferred) {  // disable_skips writes ids unread
        const auto ids = readRowsTopDown<std::uint32_t>(gbuffer.framebuffer.id(),
                                                        GL_COLOR_ATTACHMENT3, width, height,
                                                        GL_RG_INTEGER, GL_UNSIGNED_INT, 2);
        result.object_ids.resize(std::size_t(width) * height);
        result.primitive_ids.resize(std::size_t(width) * height);
        for (std::size_t i = 0; i < result.object_ids.size(); ++i) {
            result.object_ids[i] = float(ids[2 * i]) - 1.0f;
            result.primitive_ids[i] = float(ids[2 * i + 1]) - 1.0f;
        }
    }
    result.timings.push_back(
        {"readback", std::chrono::duration<double, std::milli>(Clock::now() - readback_start).count()});
    if (const char* error = gl::takeGlError(); *error)
        return runtimeError(std::string("OpenGL error during the frame: ") + error);

    if (const std::size_t saturated = countSaturatedFloats(result.radiance.pixels); saturated > 0)
        result.plan.warnings.push_back(std::to_string(saturated) +
                                       " radiance values overflowed 32-bit float and were saturated "
                                       "at its largest finite value");
    for (std::size_t i = 0; i < result.radiance.pixels.size(); i += 4)
        if (result.radiance.pixels[i + 3] > 0.0f) ++result.covered_pixels;
    result.pixel_light_pairs = std::uint64_t(result.covered_pixels) * plan.lights.lights.size();
    result.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
    return result;
}

}  // namespace gbr
