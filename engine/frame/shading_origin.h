// Where a frame puts the origin of its shading space (SPEC 4.3). Float positions keep their
// precision relative to the origin they are measured from: world space loses it far from the
// world origin, plain view space when the camera is far from what it lights (a long lens at
// 1e4 m from a 2 m scene: view-space positions of 1e4 m carry 6e-4 m of rounding). Shading
// space keeps view space's axes but moves its origin to the point of the view axis at the
// nearest depth the visible geometry can have. Then every visible point p (depth >= that
// depth) has |p - origin| <= |p - eye|: never worse than view space, and for a distant scene
// of size s, |p - origin| ~ s instead of the distance. The eye sits at -origin there. Plain
// data, composed in double: no GL.
#pragma once

#include "frame/view.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <limits>
#include <span>
#include <vector>

namespace gbr {

// An axis-aligned box; empty (min > max) for a mesh without vertices.
struct Box {
    glm::dvec3 min{std::numeric_limits<double>::infinity()};
    glm::dvec3 max{-std::numeric_limits<double>::infinity()};
    bool empty() const { return !(min.x <= max.x); }
};

// The box of each mesh's vertices in its own coordinates, one per Scene::meshes entry
// (computed once per scene: a frame transforms the boxes, not the vertices).
std::vector<Box> meshBounds(const Scene& scene);

// The shading origin of a frame, in view space: (0, 0, -z) where z is the smallest view depth
// (-z_view) that any instance's transformed box in the view volume reaches; every visible
// point lies at a depth >= z, which is what makes shading space never less precise than view
// space. The eye (0) when nothing is in view, and when a box reaches the near plane: a
// triangle the near plane clips gets new vertices whose attributes the rasteriser lerps with
// the same t as their clip coordinates; only when the interpolated position is the view-space
// position itself (clip w = -z exactly) do both round alike. With any other origin a huge
// clipped triangle (a floor under a grazing camera, 2e5 m wide) puts its near vertices
// ulp(1e5) = 8e-3 m off the pixel's ray: measured, 1.7e-3 m at 4 m and relative RMSE 6e-4
// instead of 4e-5. The geometry then starts at the eye anyway, where view space is as
// precise as it gets.
glm::dvec3 chooseShadingOrigin(const Scene& scene, std::span<const Box> mesh_bounds, const ViewSetup& view);

}  // namespace gbr
