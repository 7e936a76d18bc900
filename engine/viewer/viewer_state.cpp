#include "viewer/viewer_state.h"

#include "frame/orbit_camera.h"
#include "scene/light_generator.h"

#include <algorithm>
#include <iterator>
#include <string_view>

namespace gbr {

std::vector<LightingStrategy> knownStrategies() {
    std::vector<LightingStrategy> out = {LightingStrategy::Auto};
    out.insert(out.end(), std::begin(kStrategies), std::end(kStrategies));
    return out;
}

std::vector<GBufferLayoutKind> knownLayouts() {
    std::vector<GBufferLayoutKind> out;
    for (int i = 0; i < 64 && std::string_view(gbufferLayoutName(GBufferLayoutKind(i))) != "?"; ++i)
        out.push_back(GBufferLayoutKind(i));
    return out;
}

const std::vector<KeyBinding>& viewerKeyBindings() {
    static const std::vector<KeyBinding> kBindings = {
        {"left drag", "orbit around the scene's centre (the pivot)"},
        {"right drag", "pan (the pivot moves along)"},
        {"wheel", "zoom towards or away from the pivot"},
        {"1 .. 9", "view: final, albedo, normals, positions, depth, ambient, diffuse, specular, light-count heatmap"},
        {"0", "view: shadowed heatmap (lights that reach a pixel but are occluded there)"},
        {"L / K", "double / halve the generated lights"},
        {"space", "play / pause the light animation"},
        {"S", "next lighting strategy"},
        {"G", "next G-buffer layout"},
        {"R", "reset the camera"},
        {"F12", "screenshot to gbr-view-N.png"},
        {"Esc, Q", "quit"},
    };
    return kBindings;
}

namespace {

template <class T>
T nextOf(const std::vector<T>& cycle, T current) {
    const auto it = std::find(cycle.begin(), cycle.end(), current);
    if (it == cycle.end() || it + 1 == cycle.end()) return cycle.front();
    return *(it + 1);
}

}  // namespace

ViewerState::ViewerState(const Scene& scene, const RenderOptions& options, DisplayView view)
    : scene_(scene), options_(options), box_(sceneBox(scene)), camera_(scene.camera), pivot_(box_.centre()),
      view_(view) {
    lights_.source = scene.source;
    lights_.lights = scene.lights;
    lights_.generators = scene.generators;
    options_.display.reset();
}

RenderOptions ViewerState::renderOptions() const {
    RenderOptions o = options_;
    o.dump = displayViewNeedsGBuffer(view_);
    return o;
}

std::optional<std::string> ViewerState::rescaleLights(bool up) {
    const std::size_t total = lights_.lights.size();
    std::size_t generated = 0;
    for (const LightGenerator& g : lights_.generators) generated += g.count;
    const std::size_t singles = total - generated;
    std::size_t target = up ? std::max(total * 2, total + 1) : std::max(total / 2, singles);
    target = std::min(target, kMaxLights);
    if (target == total) return std::nullopt;
    if (auto ok = rescaleGenerators(lights_, target); !ok) return ok.error().message;
    return std::nullopt;
}

std::optional<std::string> ViewerState::handle(const InputEvent& e, PixelSize framebuffer) {
    switch (e.kind) {
        case InputEvent::Kind::Drag:
            if (e.button == MouseButton::Left) {
                const double k = orbitRadiansPerPixel(framebuffer.height);
                orbitCamera(camera_, pivot_, -e.dx * k, -e.dy * k);  // the scene turns with the cursor
            } else if (e.button == MouseButton::Right) {
                panCamera(camera_, pivot_, e.dx, e.dy, framebuffer.height);
            }
            return std::nullopt;
        case InputEvent::Kind::Scroll:
            zoomCamera(camera_, pivot_, e.dy, box_.radius());
            return std::nullopt;
        case InputEvent::Kind::Refresh: return std::nullopt;  // the loop draws again
        case InputEvent::Kind::KeyPress: break;
    }
    const Key key = e.key;
    if (key >= Key::Digit1 && key <= Key::Digit0) {
        view_ = DisplayView(int(key) - int(Key::Digit1));
        return std::nullopt;
    }
    switch (key) {
        case Key::L:
        case Key::K:
            if (lights_.generators.empty())
                return std::string("L and K rescale light generators; this scene has none");
            return rescaleLights(key == Key::L);
        case Key::Space: animating_ = !animating_; break;
        case Key::S: options_.strategy = nextOf(knownStrategies(), options_.strategy); break;
        case Key::G: options_.gbuffer = nextOf(knownLayouts(), options_.gbuffer); break;
        case Key::R:
            camera_ = scene_.camera;
            pivot_ = box_.centre();
            break;
        case Key::F12: screenshot_ = true; break;
        case Key::Escape:
        case Key::Q: quit_ = true; break;
        default: break;
    }
    return std::nullopt;
}

}  // namespace gbr
