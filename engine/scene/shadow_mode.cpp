#include "scene/shadow_mode.h"

#include <algorithm>

namespace gbr {

std::optional<ShadowMode> shadowModeFromName(std::string_view name) {
    if (name == "scene") return ShadowMode::Scene;
    if (name == "on") return ShadowMode::On;
    if (name == "off") return ShadowMode::Off;
    return std::nullopt;
}

namespace {

void applyTo(Light& light, ShadowMode mode) {
    if (mode == ShadowMode::Scene) return;
    light.shadow.casts = mode == ShadowMode::On && lightKind(light.type).shadows;
}

}  // namespace

void applyShadowMode(Scene& scene, ShadowMode mode) {
    for (Light& light : scene.lights) applyTo(light, mode);
    for (LightGenerator& generator : scene.generators) applyTo(generator.prototype, mode);
}

std::vector<std::size_t> shadowCastingLights(const Scene& scene) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].shadow.casts) out.push_back(i);
    return out;
}

std::string namedLights(const std::vector<std::size_t>& lights) {
    if (lights.empty()) return "";
    if (lights.size() == 1) return "light " + std::to_string(lights[0]);
    // A generator may make thousands: name the first few and count the rest.
    constexpr std::size_t kNamed = 8;
    std::string names;
    const std::size_t named = std::min(lights.size(), kNamed);
    for (std::size_t i = 0; i < named; ++i) {
        if (i > 0) names += i + 1 == named && named == lights.size() ? " and " : ", ";
        names += std::to_string(lights[i]);
    }
    if (named < lights.size()) names += " and " + std::to_string(lights.size() - named) + " more";
    return "lights " + names;
}

}  // namespace gbr
