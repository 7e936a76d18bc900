// The `animation` section of gbr-scene/1 (SPEC 13): light orbits.
#include "scene/scene_json_sections.h"

namespace gbr::scene_json {
namespace {

// Bounds that keep every orbit position finite and every period a usable divisor: a radius
// beyond 1e9 m would only push lights out of any scene, and a period below a microsecond
// (scaled by 0.75 per light) could round to zero in fmod.
constexpr double kMaxOrbitRadius = 1e9;
constexpr double kMinOrbitPeriod = 1e-6;

Result<LightOrbits> readLightOrbits(const Node& node) {
    GBR_TRY(checkObject(node, {"radius", "period_s", "seed"}));
    LightOrbits orbits;
    if (auto radius = node.find("radius")) {
        GBR_TRY_ASSIGN(orbits.radius, readNumber(*radius, closed(0.0, kMaxOrbitRadius)));
    }
    if (auto period = node.find("period_s")) {
        GBR_TRY_ASSIGN(orbits.period_s, readNumber(*period, atLeast(kMinOrbitPeriod)));
    }
    if (auto seed = node.find("seed")) {
        GBR_TRY_ASSIGN(orbits.seed, readSeed(*seed));
    }
    return orbits;
}

}  // namespace

Result<void> readAnimation(const Node& node, Scene& scene) {
    GBR_TRY(checkObject(node, {"light_orbits"}));
    if (auto orbits = node.find("light_orbits")) {
        GBR_TRY_ASSIGN(scene.light_orbits, readLightOrbits(*orbits));
    }
    return {};
}

}  // namespace gbr::scene_json
