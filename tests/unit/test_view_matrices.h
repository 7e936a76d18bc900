// The view and projection matrices of render/view.h makeViewSetup (reversed-Z, depth range
// [0, 1]), written out for the unit tests, which do not link the renderer.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace gbr::test {

inline glm::dmat4 perspective(double fov_y_deg, double aspect, double near, double far) {
    const double t = std::tan(glm::radians(fov_y_deg) * 0.5);
    glm::dmat4 p(0.0);
    p[0][0] = 1.0 / (t * aspect);
    p[1][1] = 1.0 / t;
    p[2][3] = -1.0;
    if (std::isinf(far)) {
        p[3][2] = near;
    } else {
        p[2][2] = near / (far - near);
        p[3][2] = near * far / (far - near);
    }
    return p;
}

inline glm::dmat4 orthographic(double half_height, double aspect, double near, double far) {
    glm::dmat4 p(0.0);
    p[0][0] = 1.0 / (half_height * aspect);
    p[1][1] = 1.0 / half_height;
    p[2][2] = 1.0 / (far - near);
    p[3][2] = far / (far - near);
    p[3][3] = 1.0;
    return p;
}

inline glm::dmat4 viewMatrix(const Camera& camera) {
    return glm::lookAt(camera.position, camera.position + camera.forward, camera.up);
}

}  // namespace gbr::test
