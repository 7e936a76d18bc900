#include "viewer/viewer_app.h"

#include "image/image.h"
#include "image/tonemap.h"
#include "lighting/light_animation.h"
#include "render/renderer.h"
#include "viewer/viewer_state.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <span>

namespace gbr {

namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

// The test hook: asks for the size, then gives the window system up to two seconds to
// deliver it, so that the next frame renders at the new size.
void resizeAndWait(Window& window, const ResizeStep& step, const ViewerOptions& options) {
    window.requestSize(step.width, step.height);
    const auto start = Clock::now();
    while (secondsBetween(start, Clock::now()) < 2.0) {
        const PixelSize s = window.framebufferSize();
        if (s.width == step.width && s.height == step.height) return;
        window.waitEvents(0.05);
    }
    const PixelSize s = window.framebufferSize();
    options.warn("the window was asked for " + std::to_string(step.width) + "x" + std::to_string(step.height) +
                 " before frame " + std::to_string(step.frame) + " and is " + std::to_string(s.width) + "x" +
                 std::to_string(s.height));
}

// F12's files: gbr-view-1.png, gbr-view-2.png, ... in the working folder, never overwriting.
std::filesystem::path nextScreenshotPath() {
    for (int i = 1;; ++i) {
        std::filesystem::path p = "gbr-view-" + std::to_string(i) + ".png";
        std::error_code ec;
        if (!std::filesystem::exists(p, ec)) return p;
    }
}

std::string formatMs(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f ms", ms);
    return text;
}

std::string titleOf(const Scene& scene, const ViewerState& state, const FrameResult& frame, double median_ms,
                    bool falls_back, const std::string& status) {
    const std::string name = scene.source.empty() ? "showcase" : std::filesystem::path(scene.source).filename().string();
    std::string strategy = strategyName(frame.plan.strategy);
    if (state.strategy() == LightingStrategy::Auto) strategy = "auto: " + strategy;
    std::string view = displayViewName(state.view());
    if (falls_back) view += " (no G-buffer: final)";
    std::string title = "gbr view | " + name + " | " + formatMs(median_ms) + " | " + strategy + " | " +
                        gbufferLayoutName(frame.plan.layout) + " | " + std::to_string(frame.plan.lights.total) +
                        " lights | " + view;
    if (state.animating()) title += " | moving";
    if (!status.empty()) title += " | " + status;
    return title;
}

}  // namespace

double steadyMedian(const std::vector<double>& ms, std::size_t warmup) {
    if (ms.empty()) return 0.0;
    std::vector<double> steady(ms.size() > warmup ? ms.begin() + std::ptrdiff_t(warmup) : ms.begin(), ms.end());
    std::sort(steady.begin(), steady.end());
    const std::size_t n = steady.size();
    return n % 2 ? steady[n / 2] : 0.5 * (steady[n / 2 - 1] + steady[n / 2]);
}

Result<ViewerReport> runViewer(const Scene& scene, Window& window, const ViewerOptions& options) {
    Renderer renderer;
    if (auto ok = renderer.setScene(scene); !ok) return std::unexpected(ok.error());
    options.note("scene uploaded in " + formatMs(renderer.lastUploadMs()));
    ViewerState state(scene, options.render, options.view);
    // The scene's animation.light_orbits, else the default orbits (lighting/light_animation.h).
    const LightOrbits orbits = scene.light_orbits.value_or(LightOrbits{});
    std::vector<Light> moving;
    double animation_s = 0.0;
    std::set<std::string> warned;
    std::string status;
    ViewerReport report;
    auto previous = Clock::now();
    auto title_at = previous - std::chrono::seconds(1);

    double exposure = scene.image.exposure;
    bool exposure_decided = !options.auto_exposure;
    PixelSize shown{};  // the size of the last frame drawn
    for (int frame = 1; options.frames == 0 || frame <= options.frames; ++frame) {
        const auto loop_start = Clock::now();
        for (const ResizeStep& step : options.resizes)
            if (step.frame == frame) resizeAndWait(window, step, options);
        const std::vector<InputEvent> events = window.pollEvents();
        for (const InputEvent& event : events)
            if (auto message = state.handle(event, window.framebufferSize())) {
                options.warn(*message);
                status = *message;
            }
        if (window.closeRequested() || state.quitRequested()) break;
        const PixelSize size = window.framebufferSize();
        // Interactive and nothing changed: the last frame still stands, so wait for input
        // instead of rendering it again (a software rasteriser would burn both cores).
        const bool unchanged = events.empty() && !state.animating() && size.width == shown.width &&
                               size.height == shown.height;
        if (size.width <= 0 || size.height <= 0 || (options.frames == 0 && frame > 1 && unchanged)) {
            window.waitEvents(0.5);
            previous = Clock::now();
            --frame;
            continue;
        }
        shown = size;

        const auto now = Clock::now();
        if (state.animating()) animation_s += secondsBetween(previous, now);
        previous = now;
        std::span<const Light> lights = state.lights();
        if (animation_s != 0.0) {  // moved once: stays where the pause left it
            animateLights(state.lights(), orbits, animation_s, moving);
            lights = moving;
        }
        ImageSettings image = scene.image;
        image.width = size.width;
        image.height = size.height;
        if (!exposure_decided) {  // once, from the first frame's view (docs/viewer.md)
            auto measured = renderer.renderFrame(FrameInput{state.camera(), image, lights}, state.renderOptions());
            if (!measured) return std::unexpected(measured.error());
            if (const auto found = autoExposure(measured->radiance)) {
                exposure = found->factor;
                char text[160];
                std::snprintf(text, sizeof text,
                              "--exposure auto: factor %.4g (the 99th percentile of %zu lit pixels' luminance, %.4g, "
                              "maps to %.4g)",
                              found->factor, found->lit_pixels, found->percentile_luminance, kAutoExposureTarget);
                options.note(text);
            } else {
                options.note("--exposure auto: no lit pixel, the exposure stays as the scene's");
            }
            exposure_decided = true;
        }
        image.exposure = exposure;
        const FrameInput input{state.camera(), image, lights};

        const bool last = options.frames > 0 && frame == options.frames;
        const bool f12 = state.takeScreenshotRequest();
        RenderOptions render = state.renderOptions();
        render.display = DisplayOutput{.view = state.view(),
                                       .mapping = displayMappingFor(state.box(), state.camera(), lights.size()),
                                       .to_window = true,
                                       .capture = f12 || (last && !options.screenshot.empty())};
        auto result = renderer.renderFrame(input, render);
        if (!result) return std::unexpected(result.error());
        for (const std::string& w : result->plan.warnings)
            if (warned.insert(w).second) options.warn(w);
        if (f12) {
            const std::filesystem::path path = nextScreenshotPath();
            if (auto ok = writePng(path, result->display); !ok) options.warn(ok.error().message);
            else status = "wrote " + path.string();
            options.note(status);
        }
        if (last && !options.screenshot.empty())
            if (auto ok = writePng(options.screenshot, result->display); !ok) return std::unexpected(ok.error());
        window.swapBuffers();

        report.frames = frame;
        report.width = size.width;
        report.height = size.height;
        report.frame_ms.push_back(result->total_ms);
        for (const PassTiming& t : result->timings) {
            auto it = std::find_if(report.pass_ms.begin(), report.pass_ms.end(),
                                   [&](const auto& p) { return p.first == t.pass; });
            if (it == report.pass_ms.end()) it = report.pass_ms.insert(report.pass_ms.end(), {t.pass, {}});
            it->second.resize(report.frame_ms.size() - 1, 0.0);
            it->second.push_back(t.ms);
        }
        report.loop_ms.push_back(secondsBetween(loop_start, Clock::now()) * 1e3);
        // A few times a second: the median of the last frames, so the number can be read.
        if (secondsBetween(title_at, Clock::now()) > 0.25 || last) {
            const std::size_t recent = std::min<std::size_t>(report.frame_ms.size(), 30);
            const std::vector<double> tail(report.frame_ms.end() - std::ptrdiff_t(recent), report.frame_ms.end());
            const bool falls_back = displayViewNeedsGBuffer(state.view()) && !result->plan.runs("debug-view");
            window.setTitle(titleOf(scene, state, *result, steadyMedian(tail, 0), falls_back, status));
            title_at = Clock::now();
        }
    }
    return report;
}

}  // namespace gbr
