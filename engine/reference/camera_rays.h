// Primary rays of the reference renderer: one per pixel centre, with exactly the camera
// conventions of the GL renderer (SPEC 2, docs/reference.md), so both see the same scene.
#pragma once

#include "scene/scene.h"
#include "util/error.h"

#include <glm/glm.hpp>

namespace gbr::reference {

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};  // unit length
};

// The camera basis and the mapping from pixels to rays. Pixel (i, j) is column i, row j from
// the top, sampled at its centre.
class CameraRays {
public:
    // Fails (BadInput) when forward is zero, forward and up are parallel, the image size is
    // outside 1..kMaxImageSide, or the field of view / ortho height is not usable.
    static Result<CameraRays> make(const Camera& camera, int width, int height);

    Ray ray(int i, int j) const;
    // Distance of a point along the view axis; the rasterizer clips against near/far on this.
    double viewDepth(const glm::dvec3& point) const;
    // Unit direction from a point towards the eye (-forward for orthographic cameras).
    glm::dvec3 toEye(const glm::dvec3& point) const;
    // The ray-parameter range whose view depth lies in [near, far] (far may be +inf).
    double tMin(const Ray& ray) const;
    double tMax(const Ray& ray) const;

    double nearPlane() const { return near_; }
    double farPlane() const { return far_; }
    const glm::dvec3& eye() const { return eye_; }
    const glm::dvec3& forward() const { return forward_; }
    const glm::dvec3& right() const { return right_; }
    const glm::dvec3& trueUp() const { return true_up_; }

private:
    glm::dvec3 eye_{0.0};
    glm::dvec3 forward_{0.0, 0.0, -1.0};
    glm::dvec3 right_{1.0, 0.0, 0.0};
    glm::dvec3 true_up_{0.0, 1.0, 0.0};
    bool orthographic_ = false;
    double half_height_ = 1.0;  // tan(fov_y / 2), or the ortho half height in metres
    double aspect_ = 1.0;       // width / height
    double width_ = 1.0;
    double height_ = 1.0;
    double near_ = 0.1;
    double far_ = 1000.0;
};

}  // namespace gbr::reference
