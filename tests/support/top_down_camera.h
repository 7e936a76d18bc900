// The shadow tests' analytic frame: an orthographic camera 10 m above `origin`, looking
// straight down at the floor plane through it, image up along -z, so that a pixel covers
// 2 half_height / (image height) metres of floor everywhere and a shadow's outline on the
// floor can be written in closed form in pixels.
#pragma once

#include "scene/scene.h"

namespace gbr::test {

inline void lookStraightDown(Camera& camera, const glm::dvec3& origin, double half_height) {
    camera.projection = Projection::Orthographic;
    camera.position = origin + glm::dvec3(0.0, 10.0, 0.0);
    camera.forward = {0.0, -1.0, 0.0};
    camera.up = {0.0, 0.0, -1.0};
    camera.ortho_half_height = half_height;
    camera.near = 0.1;
    camera.far = 100.0;
}

}  // namespace gbr::test
