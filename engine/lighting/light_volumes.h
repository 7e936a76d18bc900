// Strategy volumes' proxies (SPEC 5): per point light a sphere, per spot light a cone, as
// closed convex triangle meshes that contain the light's padded bounds (lighting/light_bounds.h).
// Drawn with front faces culled, each pixel whose ray meets a proxy is covered by exactly one
// of its back faces, so a light is evaluated at most once per pixel; the unit meshes are
// circumscribed (every face lies outside the true sphere or cone), so coarse tessellation
// never clips the bound. Plain data: no GL.
#pragma once

#include "lighting/light_bounds.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace gbr {

// Triangle lists, counter-clockwise seen from outside.
// The unit sphere's proxy: every face's plane at distance >= 1 from the origin, so it holds
// the unit ball.
const std::vector<glm::dvec3>& unitSphereProxy();
// The unit cone's proxy, apex at the origin, axis +z, flat cap at z = 1: it holds the
// circular cone {0 <= z <= 1, |(x, y)| <= z} (a pyramid whose cap polygon circumscribes the
// unit circle).
const std::vector<glm::dvec3>& unitConeProxy();

enum class VolumeShape {
    None,        // the light reaches nothing: no draw
    Sphere,      // unitSphereProxy() through `model`
    Cone,        // unitConeProxy() through `model`
    Everywhere,  // unbounded (no cutoff, no range) or too large for float: a fullscreen triangle
};

// The padding beyond the bounds, so the depth test and rasterisation of the float proxy never
// cut into them: a relative part of the radius, and a part of the distance from the eye, the
// scale of the float rounding of the proxy's vertices, of the G-buffer depth and of the
// positions (about 1e-7 of it each). Both far above the errors, far below a pixel's worth.
inline constexpr double kVolumeRadiusPad = 1e-4;
inline constexpr double kVolumeDistancePad = 1e-5;
// And this many steps of the float depth buffer, as view distance, over the proxy's depth
// range: the depth test compares two rounded depths. Under reversed-Z perspective a step is
// about 1.2e-7 of the distance (inside kVolumeDistancePad); an orthographic depth is linear
// over near..far (1e7 when far is infinite, view.h), so a step is about 1.2 m there.
inline constexpr double kVolumeDepthSteps = 8.0;

// The view distance one float step of the depth buffer spans at view distance z (> 0) under
// `projection` (reversed-Z, depth = clip z / w): ulp(depth) / |d depth / dz|, ulp as 2^-23
// of |depth|.
double depthStepAt(const glm::dmat4& projection, double z);
// Beyond this size (view-space units) a proxy becomes Everywhere: its float vertices would
// lose the padding to rounding.
inline constexpr double kVolumeMaxExtent = 1e15;

struct LightVolume {
    VolumeShape shape = VolumeShape::None;
    std::uint32_t light = 0;   // index into the light list
    glm::dmat4 model{1.0};     // unit proxy -> view space (determinant > 0: winding kept)
};

// The volume of one light from its bounds in view space (the eye at the origin), under the
// frame's projection (for the depth-buffer part of the padding).
LightVolume lightVolume(const LightBounds& bounds, std::uint32_t light, const glm::dmat4& projection);

}  // namespace gbr
