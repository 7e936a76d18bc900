// The error the light cutoff of SPEC 4.4 can introduce, stated for a scene: what `--explain`
// and `--stats` report, so that "0 lights dropped" cannot hide an image that differs from
// the exact one. Plain data: no GL.
//
// Where a light is culled by the cutoff, max(intensity) / D(d) < EPS, and its exact
// contribution there is that times (k_d C_dif max(n.l, 0) + k_s C_spec spec) times the spot
// factor, each factor at most 1 except the material's: so it is below EPS x R, R the largest
// k_d max(C_dif) + k_s max(C_spec) of the scene's materials (at most 1 under the energy rule of
// SPEC 3; taken as at least 1 so that textures and toon bands cannot exceed it). A pixel loses
// less than EPS x R x (the lights culled there), and at most EPS x R x `limited_lights`, the
// lights whose reach the cutoff shortens (no `range`, or a range beyond the cutoff radius).
#pragma once

#include "scene/scene.h"

#include <cstddef>

namespace gbr {

struct CutoffBound {
    double eps = 0.0;
    std::size_t limited_lights = 0;  // point and spot lights the cutoff can cull somewhere
    double reflectance = 1.0;        // R above
    // Per pixel and channel, in linear radiance: EPS x R x limited_lights (0 when exact).
    double max_error() const { return eps * reflectance * double(limited_lights); }
};

CutoffBound cutoffBound(const Scene& scene, double eps);

}  // namespace gbr
