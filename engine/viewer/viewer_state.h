// What the user changes in gbr view (SPEC 10), and how input changes it: the camera and its
// orbit pivot, the debug view, the lighting strategy and G-buffer layout, the generated light
// count and the light animation. docs/viewer.md lists the bindings. No GL and no window
// system: events arrive as platform/window.h's plain InputEvents.
#pragma once

#include "frame/display_view.h"
#include "frame/frame_plan.h"
#include "frame/scene_box.h"
#include "platform/window.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gbr {

// The S and G cycles: auto, then every strategy that renders (frame_plan.h's kStrategies);
// every layout gbufferLayoutName knows, in enum order. A new one joins by itself.
std::vector<LightingStrategy> knownStrategies();
std::vector<GBufferLayoutKind> knownLayouts();

struct KeyBinding {
    const char* keys;
    const char* action;
};
// For --help and docs/viewer.md, in the order users look for them.
const std::vector<KeyBinding>& viewerKeyBindings();

class ViewerState {
public:
    // `options`: strategy, layout and cutoff as given on the command line.
    ViewerState(const Scene& scene, const RenderOptions& options, DisplayView view);

    // Applies one event; returns a message when it cannot do what it asks (L in a scene
    // without light generators). `framebuffer` scales drags.
    std::optional<std::string> handle(const InputEvent& event, PixelSize framebuffer);

    const Camera& camera() const { return camera_; }
    const glm::dvec3& pivot() const { return pivot_; }
    const SceneBox& box() const { return box_; }
    DisplayView view() const { return view_; }
    LightingStrategy strategy() const { return options_.strategy; }
    GBufferLayoutKind layout() const { return options_.gbuffer; }
    bool animating() const { return animating_; }
    bool quitRequested() const { return quit_; }
    // True once after F12.
    bool takeScreenshotRequest() { return std::exchange(screenshot_, false); }
    // The lights at their spawn positions, rescaled by L and K.
    const std::vector<Light>& lights() const { return lights_.lights; }
    // The frame's options for the current state, without the display output: the strategy,
    // the layout, the cutoff, and dump where the view shows G-buffer layers or terms.
    RenderOptions renderOptions() const;

private:
    std::optional<std::string> rescaleLights(bool up);

    const Scene& scene_;
    Scene lights_;  // only the lights and their generators (what rescaleGenerators changes)
    RenderOptions options_;
    SceneBox box_;
    Camera camera_;
    glm::dvec3 pivot_;
    DisplayView view_;
    bool animating_ = false;
    bool quit_ = false;
    bool screenshot_ = false;
};

}  // namespace gbr
