#include "scene/default_rig.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace gbr {

void applyDefaultRig(Scene& scene) {
    const Camera& cam = scene.camera;
    const glm::dvec3 forward = glm::normalize(cam.forward);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, cam.up));
    const glm::dvec3 up = glm::cross(right, forward);
    scene.lights.clear();
    scene.generators.clear();
    for (const RigLight& r : kDefaultRig) {
        Light light;
        light.type = LightType::Directional;
        const double az = glm::radians(r.azimuth_deg), el = glm::radians(r.elevation_deg);
        const glm::dvec3 from = std::cos(el) * (std::sin(az) * right - std::cos(az) * forward) +
                                std::sin(el) * up;
        // A directional light's direction is its direction of travel: away from the light.
        light.direction = -glm::normalize(from);
        light.intensity = glm::dvec3(r.intensity);
        // SPEC 4.5: the key light casts a shadow (the map's defaults); fill and rim do not.
        light.shadow.casts = std::string_view(r.role) == "key";
        scene.lights.push_back(light);
    }
    scene.ambient = glm::dvec3(kDefaultRigAmbient);
    scene.environment = kDefaultRigEnvironment;
    scene.default_lights = true;
}

std::string describeDefaultRig() {
    std::string text;
    for (const RigLight& r : kDefaultRig) {
        char part[128];
        std::snprintf(part, sizeof part, "%s%s %.2g (azimuth %g, elevation %g deg)",
                      text.empty() ? "" : ", ", r.role, r.intensity, r.azimuth_deg, r.elevation_deg);
        text += part;
    }
    char ambient[64];
    std::snprintf(ambient, sizeof ambient, " and ambient %.2g", kDefaultRigAmbient);
    return "directional " + text + ambient;
}

}  // namespace gbr
