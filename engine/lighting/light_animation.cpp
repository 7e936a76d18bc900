#include "lighting/light_animation.h"

#include "scene/light_generator.h"

#include <cmath>

namespace gbr {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
}

Orbit orbitOf(const LightOrbits& orbits, std::size_t index, const glm::dvec3& spawn) {
    SplitMix64 random(orbits.seed + std::uint64_t(index) * 0x9e3779b97f4a7c15ull);
    Orbit orbit;
    orbit.centre = spawn;
    orbit.radius = orbits.radius;
    orbit.period_s = orbits.period_s * (0.75 + 0.5 * random.nextUnit());
    orbit.phase = kTwoPi * random.nextUnit();
    orbit.sense = random.nextUnit() < 0.5 ? -1.0 : 1.0;
    return orbit;
}

glm::dvec3 orbitPosition(const Orbit& orbit, double time_s) {
    // fmod is exact, so the fraction of a turn keeps its precision however long the run.
    double turns = std::fmod(time_s, orbit.period_s) / orbit.period_s;
    if (turns < 0.0) turns += 1.0;
    const double angle = orbit.phase + orbit.sense * kTwoPi * turns;
    return orbit.centre + orbit.radius * glm::dvec3(std::cos(angle), 0.0, std::sin(angle));
}

void animateLights(const std::vector<Light>& spawn, const LightOrbits& orbits, double time_s,
                   std::vector<Light>& out) {
    out.resize(spawn.size());
    for (std::size_t i = 0; i < spawn.size(); ++i) {
        out[i] = spawn[i];
        if (!lightKind(spawn[i].type).positioned) continue;
        out[i].position = orbitPosition(orbitOf(orbits, i, spawn[i].position), time_s);
    }
}

}  // namespace gbr
