// gbr view [SCENE]: the interactive window of SPEC 10 (engine/viewer/viewer_app.h), and its
// scripted form for tests and captures: --frames N [--screenshot FILE].
#include "cli/cli_common.h"
#include "cli/subcommands.h"
#include "gl/debug_output.h"
#include "platform/window.h"
#include "render/renderer.h"
#include "viewer/viewer_app.h"
#include "viewer/viewer_state.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>

namespace gbr::cli {

namespace {

// "K:WxH": before frame K, resize the window to W x H (a hidden test hook).
Result<ResizeStep> parseResize(const std::string& text) {
    static const std::regex kStep(R"(^([0-9]{1,6}):([0-9]{1,5})x([0-9]{1,5})$)");
    std::smatch m;
    if (!std::regex_match(text, m, kStep))
        return badInput("--resize-at: expected FRAME:WxH such as 2:320x180, got '" + text + "'");
    ResizeStep step{std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3])};
    if (step.frame < 1 || step.width < 1 || step.height < 1 || step.width > kMaxImageSide ||
        step.height > kMaxImageSide)
        return badInput("--resize-at " + text + ": the frame counts from 1 and each side must be in 1.." +
                        std::to_string(kMaxImageSide));
    return step;
}

std::string bindingsHelp() {
    std::string text = "Keys and mouse:\n";
    for (const KeyBinding& b : viewerKeyBindings()) {
        std::string keys = b.keys;
        keys.resize(std::max<std::size_t>(keys.size(), 12), ' ');
        text += "  " + keys + "  " + b.action + "\n";
    }
    return text;
}

class ViewCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("view", "open SCENE in an interactive window (needs a display: X11, or xvfb-run)");
        command_->add_option("SCENE", scene_path_, "scene file; omitted: the built-in showcase scene");
        command_->add_option("--frames", frames_, "render this many frames, then exit (scripted runs, tests)")
            ->check(CLI::Range(1, 1000000));
        command_->add_option("--screenshot", screenshot_, "with --frames: write the last frame as it is shown to FILE.png")
            ->needs("--frames");
        std::string views;
        for (const std::string& v : displayViewNames()) views += (views.empty() ? "" : ", ") + v;
        command_->add_option("--view", view_, "start in this view: " + views)
            ->check(CLI::IsMember(displayViewNames()))
            ->capture_default_str();
        // A test hook, hidden from --help (empty group): FRAME:WxH, repeatable.
        command_->add_option("--resize-at", resizes_, "resize the window before a frame")->group("");
        command_->add_flag("--explain", options_.explain, "print the first frame's plan (passes, attachments, variants, lights) first");
        addCommonOptions(*command_, options_, {.samples = false, .explain = false, .stats = false, .exposure = true});
        // Accepted, so that one command line serves render and view, but the window makes its
        // own context: say so rather than offer a choice that does nothing.
        command_->get_option("--backend")
            ->description("ignored: the window makes its own GL context (GLFW: GLX or EGL); a value other than auto warns");
        command_->footer(bindingsHelp());
    }

    Result<void> execute() override {
        if (auto ok = checkOutputs({{"--screenshot", screenshot_}}); !ok) return ok;
        if (!screenshot_.empty() && std::filesystem::path(screenshot_).extension() != ".png")
            return badInput("--screenshot " + screenshot_ + ": a screenshot is a .png file");
        ViewerOptions viewer;
        for (const std::string& r : resizes_) {
            auto step = parseResize(r);
            if (!step) return std::unexpected(step.error());
            viewer.resizes.push_back(*step);
        }
        viewer.view = *displayViewFromName(view_);
        viewer.frames = frames_;
        viewer.screenshot = screenshot_;
        viewer.warn = [this](const std::string& m) { printWarning(options_, m); };
        viewer.note = [this](const std::string& m) { printNote(options_, m); };
        if (options_.backend != "auto")
            printWarning(options_, "--backend " + options_.backend + " does not apply to gbr view: its context is the window's");
        auto exposure = exposureChoice(options_);
        if (!exposure) return std::unexpected(exposure.error());
        viewer.auto_exposure = exposure->automatic;
        auto scene = loadSceneForCommand(scene_path_, options_);
        if (!scene) return std::unexpected(scene.error());
        auto render_options = renderOptionsFrom(options_);
        if (!render_options) return std::unexpected(render_options.error());
        viewer.render = *render_options;
        if (options_.explain) {
            RenderOptions first = ViewerState(*scene, viewer.render, viewer.view).renderOptions();
            first.display = DisplayOutput{.view = viewer.view};
            auto plan = Renderer::plan(*scene, first);
            if (!plan) return std::unexpected(plan.error());
            std::fputs(plan->explain().c_str(), stdout);
        }

        WindowOptions window_options{.width = scene->image.width, .height = scene->image.height};
#ifdef GBR_GL_DEBUG
        window_options.debug = true;
#endif
        window_options.vsync = frames_ == 0;  // scripted runs go as fast as they can
        auto window = createGlfwWindow(window_options);
        if (!window) return std::unexpected(window.error());
        if (window_options.debug) gl::enableDebugOutput();
        const GlInfo gl = queryGlInfo((*window)->backendName());
        printNote(options_, "window: GL " + gl.version + " on " + gl.renderer);

        auto report = runViewer(*scene, **window, viewer);
        if (!report) return std::unexpected(report.error());
        if (!screenshot_.empty()) printNote(options_, "wrote " + screenshot_);
        // The steady state: frames after the first two (shader compilation and first-use
        // allocation land there).
        constexpr std::size_t kWarmup = 2;
        char line[256];
        std::snprintf(line, sizeof line,
                      "%d frames at %dx%d: median frame %.2f ms (Renderer::renderFrame, every pass timed around "
                      "glFinish, present included), median loop %.2f ms (input, frame, swap); first %zu frames "
                      "left out",
                      report->frames, report->width, report->height, steadyMedian(report->frame_ms, kWarmup),
                      steadyMedian(report->loop_ms, kWarmup), report->frame_ms.size() > kWarmup ? kWarmup : 0);
        printNote(options_, line);
        if (!report->frame_ms.empty()) {
            std::snprintf(line, sizeof line, "first frame %.2f ms (shader compilation, first allocations); median ms per pass:",
                          report->frame_ms.front());
            std::string passes = line;
            for (const auto& [name, ms] : report->pass_ms) {
                std::snprintf(line, sizeof line, " %s %.2f", name.c_str(), steadyMedian(ms, kWarmup));
                passes += line;
            }
            printNote(options_, passes);
        }
        return {};
    }

private:
    std::string scene_path_;
    int frames_ = 0;
    std::string screenshot_;
    std::string view_ = "final";
    std::vector<std::string> resizes_;
    CommonOptions options_;
};

}  // namespace

std::unique_ptr<Subcommand> makeViewCommand() { return std::make_unique<ViewCommand>(); }

}  // namespace gbr::cli
