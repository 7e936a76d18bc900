// gbr view's loop (SPEC 10): input into the ViewerState, every frame through
// Renderer::renderFrame with the display output (the tonemap or a debug view, presented on
// the GPU), screenshots, the title, and the frame times for the exit report.
#pragma once

#include "frame/display_view.h"
#include "frame/frame_plan.h"
#include "platform/window.h"
#include "scene/scene.h"
#include "util/error.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace gbr {

// Before frame `frame` (1-based) the window is asked for `width` x `height` (tests).
struct ResizeStep {
    int frame = 0;
    int width = 0;
    int height = 0;
};

struct ViewerOptions {
    RenderOptions render;  // strategy, layout, cutoff
    DisplayView view = DisplayView::Final;
    int frames = 0;          // > 0: render this many frames, then exit
    std::string screenshot;  // with frames: the last frame's screenshot (PNG)
    std::vector<ResizeStep> resizes;
    // --exposure auto: the first frame is also rendered to the CPU, and image/tonemap.h's
    // autoExposure of its radiance is the exposure of every frame after (a number given is the
    // scene's exposure already).
    bool auto_exposure = false;
    std::function<void(const std::string&)> warn = [](const std::string&) {};
    std::function<void(const std::string&)> note = [](const std::string&) {};
};

struct ViewerReport {
    int frames = 0;
    int width = 0, height = 0;           // of the last frame
    std::vector<double> frame_ms;        // Renderer::renderFrame per frame (passes timed around glFinish)
    std::vector<double> loop_ms;         // the whole iteration: input, frame, swap
    // Per pass that ran, in the order of the last frame: its ms per frame (0 where it did not run).
    std::vector<std::pair<std::string, std::vector<double>>> pass_ms;
};

// Median over the frames after the first `warmup` (all of them when there are no more).
double steadyMedian(const std::vector<double>& ms, std::size_t warmup);

// Runs until the window closes, Escape or Q, or `frames` frames. The scene must outlive it.
Result<ViewerReport> runViewer(const Scene& scene, Window& window, const ViewerOptions& options);

}  // namespace gbr
