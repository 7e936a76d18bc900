// From a ray hit to a surface ready to shade, with the GL renderer's rules for facing,
// normals, colours and alpha (docs/reference.md, "Surfaces").
#pragma once

#include "reference/bvh.h"
#include "reference/camera_rays.h"
#include "reference/scene_geometry.h"
#include "reference/shading.h"

#include <cstdint>

namespace gbr::reference {

// What a ray does at a hit.
enum class HitKind {
    Ignored,      // passes through: back face of a single-sided material, masked-out texel,
                  // or outside the near/far depth range
    Opaque,       // stops the ray
    Transparent,  // composited over what lies behind it
};

HitKind classifyHit(const SceneGeometry& geometry, const CameraRays& camera, const Ray& ray,
                    const BvhHit& hit);

// Whether the surface a ray hits blocks light (SPEC 4.5): opaque and alpha-masked surfaces
// where their alpha passes the cutoff do, from either side; blended (transparent) ones do not.
bool blocksLight(const SceneGeometry& geometry, const BvhHit& hit);

struct SurfacePoint {
    Surface surface;
    double alpha = 1.0;  // opacity x texture alpha x vertex alpha, clamped to [0, 1]
    std::uint32_t instance = 0;
    std::uint32_t triangle = 0;  // index within the instance's mesh
};

SurfacePoint surfaceAt(const SceneGeometry& geometry, const CameraRays& camera,
                       const BvhHit& hit);

}  // namespace gbr::reference
