// The world-space box around every placed mesh of a scene: the viewer orbits its centre and
// scales the positions and depth views to it. Plain data: no GL.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace gbr {

struct SceneBox {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    bool empty = true;  // no vertex: min = max = origin
    glm::dvec3 centre() const { return 0.5 * (min + max); }
    double radius() const { return 0.5 * glm::length(max - min); }  // half the diagonal
};

// Every instance's vertices through its transform, in double.
SceneBox sceneBox(const Scene& scene);

}  // namespace gbr
