// Moving lights (SPEC 13's animation.light_orbits, for gbr view and gbr render --frames): each
// point and spot light circles its position in a horizontal plane, with its own period, phase
// and sense drawn from a seed, so time t gives the same positions on every run and machine.
// At t = 0 a light stands at its phase angle on the circle, `radius` from its position, not at
// the position itself. Plain data: no GL.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gbr {

// LightOrbits (the parameters, as a scene file gives them) lives in scene/scene.h.

struct Orbit {
    glm::dvec3 centre{0.0};  // the spawn point
    double radius = 0.0;
    double period_s = 1.0;
    double phase = 0.0;      // radians at t = 0, measured from +x towards +z
    double sense = 1.0;      // +1: from +x towards +z; -1: the other way
};

// Light `index`'s orbit: its period, phase and sense come from splitmix64 seeded with
// seed + index * 0x9e3779b97f4a7c15 (three draws), independent of every other light.
Orbit orbitOf(const LightOrbits& orbits, std::size_t index, const glm::dvec3& spawn);

// centre + radius (cos a, 0, sin a) with a = phase + sense * 2 pi fmod(t, period) / period;
// t in seconds, any finite value (negative too).
glm::dvec3 orbitPosition(const Orbit& orbit, double time_s);

// `spawn` with every point and spot light moved to its orbit position at `time_s` (light i
// has orbit orbitOf(orbits, i, spawn[i].position)); directional lights and every other field
// unchanged. `out` is resized to spawn.size(), so a caller can reuse it frame after frame.
void animateLights(const std::vector<Light>& spawn, const LightOrbits& orbits, double time_s,
                   std::vector<Light>& out);

}  // namespace gbr
