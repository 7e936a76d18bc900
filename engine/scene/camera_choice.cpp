#include "scene/camera_choice.h"

#include "scene/default_rig.h"
#include "scene/framing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gbr {

std::string describeCamera(const SceneCamera& c) {
    std::string text = "cameras[" + std::to_string(c.index) + "]";
    if (!c.name.empty()) text += " '" + c.name + "'";
    return text;
}

namespace {

// "cameras[0] 'Front', cameras[1], auto (the framing camera)": what a user may write instead.
std::string available(const Scene& scene) {
    std::string text;
    for (const SceneCamera& c : scene.cameras) text += describeCamera(c) + ", ";
    if (scene.cameras.empty() && !scene.framing_camera) text += "0 (the scene's camera), ";
    return text + "auto (the framing camera)";
}

bool isIndex(const std::string& s) {
    return !s.empty() && s.size() <= 9 && std::all_of(s.begin(), s.end(), [](char c) {
        return c >= '0' && c <= '9';
    });
}

void useFraming(Scene& scene) {
    scene.camera = framingCamera(scene, double(scene.image.width) / scene.image.height);
    scene.framing_camera = true;
    scene.active_camera = -1;
}

// One warning when the file's camera leaves part of the model outside the image.
void warnIfCropped(Scene& scene) {
    if (scene.framing_camera || scene.active_camera < 0 ||
        std::size_t(scene.active_camera) >= scene.cameras.size())
        return;
    const auto fit = modelInFrame(scene, scene.camera, double(scene.image.width) / scene.image.height);
    if (!fit || !fit->crops() || fit->camera_inside_bounds) return;
    const double share = 100.0 * double(fit->outside) / double(fit->vertices);
    char percent[16];
    std::snprintf(percent, sizeof percent, share < 1.0 ? "%.1f%%" : "%.0f%%", share);
    scene.warnings.push_back((scene.source.empty() ? std::string() : scene.source + ": ") +
                             describeCamera(scene.cameras[std::size_t(scene.active_camera)]) +
                             " crops the model: " + percent + " of its vertices lie outside the " +
                             std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) +
                             " image; --camera auto frames all of it");
}

}  // namespace

Result<void> chooseCamera(Scene& scene, const std::string& choice, bool keep_size) {
    const SceneCamera* chosen = nullptr;
    if (choice.empty()) {
        if (!scene.framing_camera) {
            warnIfCropped(scene);
            return {};
        }
        useFraming(scene);  // fitted to the final size
    } else if (choice == "auto") {
        useFraming(scene);
        scene.notes.push_back("--camera auto: the framing camera looks at the model from the "
                              "front and above");
    } else {
        for (const SceneCamera& c : scene.cameras)
            if (isIndex(choice) ? c.index == std::stoi(choice) : c.name == choice) {
                chosen = &c;
                break;
            }
        if (!chosen && choice == "0" && scene.cameras.empty() && !scene.framing_camera)
            return {};  // a scene file's one camera
        if (!chosen)
            return badInput("--camera " + choice + ": the scene has no camera " +
                            (isIndex(choice) ? "with that index" : "of that name") +
                            "; choose one of " + available(scene));
        scene.camera = chosen->camera;
        scene.framing_camera = false;
        scene.active_camera = int(chosen - scene.cameras.data());
        if (!keep_size && chosen->aspect) {
            const double width = std::round(scene.image.height * *chosen->aspect);
            scene.image.width = int(std::clamp(width, 1.0, double(kMaxImageSide)));
        }
        scene.notes.push_back("--camera " + choice + ": " + describeCamera(*chosen) + ", image " +
                              std::to_string(scene.image.width) + "x" +
                              std::to_string(scene.image.height));
        warnIfCropped(scene);
    }
    if (scene.default_lights) applyDefaultRig(scene);
    return {};
}

}  // namespace gbr
