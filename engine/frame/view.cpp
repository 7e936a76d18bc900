#include "frame/view.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace gbr {

glm::dmat4 ViewSetup::worldToShading() const {
    return glm::translate(glm::dmat4(1.0), -shading_origin) * view;
}

ViewSetup makeViewSetup(const Camera& camera, int width, int height) {
    ViewSetup v;
    v.width = width;
    v.height = height;
    v.eye = camera.position;
    v.view = glm::lookAt(camera.position, camera.position + camera.forward, camera.up);
    v.orthographic = camera.projection == Projection::Orthographic;
    const double aspect = double(width) / double(height);
    const double n = camera.near;
    const double f = camera.far;
    glm::dmat4 p(0.0);
    if (!v.orthographic) {
        // depth = z_clip / w_clip with w_clip = -z_view = d: depth = -A + B / d, so that
        // depth(near) = 1 and depth(far) = 0; for an infinite far A = 0 and B = near.
        const double t = std::tan(glm::radians(camera.fov_y_deg) * 0.5);
        p[0][0] = 1.0 / (t * aspect);
        p[1][1] = 1.0 / t;
        p[2][3] = -1.0;
        if (std::isinf(f)) {
            p[2][2] = 0.0;
            p[3][2] = n;
        } else {
            p[2][2] = n / (f - n);
            p[3][2] = n * f / (f - n);
        }
    } else {
        const double far = std::isinf(f) ? n + kOrthoDepth : f;
        const double h = camera.ortho_half_height;
        p[0][0] = 1.0 / (h * aspect);
        p[1][1] = 1.0 / h;
        p[2][2] = 1.0 / (far - n);  // depth = (far + z_view) / (far - near)
        p[3][2] = far / (far - n);
        p[3][3] = 1.0;
    }
    v.projection = p;
    return v;
}

ViewSetup cubeFaceView(const glm::dvec3& center, int face, int side, double near, double far) {
    // Forward and up per face: with these, a direction's view-space x and y over its major
    // axis are GL's (s_c, t_c) / |m_a| (GL 4.5 core, table 8.19), i.e. the cube texel's place.
    static const glm::dvec3 kForward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::dvec3 kUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    Camera camera;
    camera.position = center;
    camera.forward = kForward[face];
    camera.up = kUp[face];
    camera.projection = Projection::Perspective;
    camera.fov_y_deg = 90.0;
    camera.near = near;
    camera.far = far;
    return makeViewSetup(camera, side, side);
}

}  // namespace gbr
