// From the scene's lights to the list the shaders loop over: lights with zero intensity and
// lights whose padded bounds (range, the cutoff radius of SPEC 4.4, spot cones; see
// lighting/light_bounds.h) miss the view frustum are dropped, the rest are sorted by type
// (directional, point, spot) and moved, in double, into shading space, where the shaders
// light: view space moved so that a point near the visible geometry is its origin (SPEC 4.3,
// frame/shading_origin.h). Plain data: no GL.
#pragma once

#include "lighting/gpu_tables.h"
#include "lighting/light_bounds.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace gbr {

// The six planes of a view volume in view space, as (n, d) with n.p + d >= 0 inside.
struct ViewFrustum {
    std::vector<glm::dvec4> planes;
    bool intersectsSphere(const glm::dvec3& centre, double radius) const;
};
ViewFrustum frustumFromProjection(const glm::dmat4& projection);

struct LightList {
    std::vector<GpuLight> lights;  // one run per kind (directional, point, spot); in shading space
    // Where each of `lights` can reach, in view space (eye at the origin), padded
    // (lighting/light_bounds.h) for the shader's float arithmetic in shading space: what
    // tiled, clustered and volume culling test. Same order as `lights`.
    std::vector<LightBounds> bounds;
    // What the shaders test before they load a light (shaders/common/scene_data.glsl,
    // u_light_reach): each light's padded reach sphere in shading space as
    // lighting/light_bounds.h shaderReachSphere packs it. Same order as `lights`.
    std::vector<glm::vec4> reach_spheres;
    // The index in buildLightList's `lights` each record came from, same order as `lights`:
    // what the shadow maps read a light's world position, direction and map settings from.
    std::vector<std::uint32_t> source;
    // One run per light kind, in kLightKinds' order (util/light_kinds.h): the lights of kind
    // k are [begin(k), end(k)); the shaders' u_light_ranges holds the ends.
    std::array<std::uint32_t, kLightKindCount> ends{};
    std::uint32_t begin(LightType type) const { return kindIndex(type) == 0 ? 0u : ends[kindIndex(type) - 1]; }
    std::uint32_t end(LightType type) const { return ends[kindIndex(type)]; }
    // Within each kind's run the lights that cast a shadow (Light::shadow, whether or not
    // they get a map) come first, in input order, then the others: lights [begin(k),
    // casting_ends[k]) cast. The shaders read these ends with the shadow records.
    std::array<std::uint32_t, kLightKindCount> casting_ends{};
    std::size_t count(LightType type) const { return end(type) - begin(type); }
    // The kind whose run holds light `index`.
    LightType kindAt(std::size_t index) const {
        std::size_t k = 0;
        while (k + 1 < kLightKindCount && index >= ends[k]) ++k;
        return kLightKinds[k].type;
    }
    // The directional lights come first and are in no culled list: lights [0, this) of
    // every pixel (LightKind::positioned is false for them alone).
    std::uint32_t unboundedEnd() const { return end(LightType::Directional); }
    std::size_t total = 0;
    std::size_t dropped_zero = 0;     // zero intensity
    std::size_t dropped_outside = 0;  // bounds miss the frustum
};

// `view` maps world to view space, `frustum` is in view space, `shading_origin` is the
// shading space's origin in view space (the eye, 0, gives plain view space).
// `keep_zero_intensity` lists lights of zero intensity too (they add exactly 0 to every
// pixel); tests use it to show that dropping them changes nothing.
LightList buildLightList(const std::vector<Light>& lights, const glm::dmat4& view,
                         const ViewFrustum& frustum, double cutoff,
                         bool keep_zero_intensity = false,
                         const glm::dvec3& shading_origin = glm::dvec3(0.0));

}  // namespace gbr
