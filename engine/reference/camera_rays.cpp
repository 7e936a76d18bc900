#include "reference/camera_rays.h"

#include "reference/message.h"
#include "util/pi.h"
#include "util/shading_constants.h"

#include <cmath>

namespace gbr::reference {

namespace {
}  // namespace

Result<CameraRays> CameraRays::make(const Camera& camera, int width, int height) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        return badInput(message("reference: image size ", width, "x", height, " outside 1..",
                                kMaxImageSide));
    const double forward_len2 = glm::dot(camera.forward, camera.forward);
    if (!(forward_len2 > kMinSquaredLength) || !std::isfinite(forward_len2))
        return badInput("reference: camera.forward is zero or not finite");
    CameraRays rays;
    rays.eye_ = camera.position;
    // Scene::camera.forward is documented as unit; normalising again costs at most an ulp and
    // protects hand-built scenes.
    rays.forward_ = camera.forward / std::sqrt(forward_len2);
    const glm::dvec3 side = glm::cross(rays.forward_, camera.up);
    const double side_len2 = glm::dot(side, side);
    if (!(side_len2 > kMinSquaredLength) || !std::isfinite(side_len2))
        return badInput("reference: camera.up is zero or parallel to the view direction");
    rays.right_ = side / std::sqrt(side_len2);
    rays.true_up_ = glm::cross(rays.right_, rays.forward_);
    rays.orthographic_ = camera.projection == Projection::Orthographic;
    if (rays.orthographic_) {
        if (!(camera.ortho_half_height > 0.0) || !std::isfinite(camera.ortho_half_height))
            return badInput("reference: camera ortho_half_height must be finite and > 0");
        rays.half_height_ = camera.ortho_half_height;
    } else {
        if (!(camera.fov_y_deg > 0.0 && camera.fov_y_deg < 180.0))
            return badInput("reference: camera fov_y_deg must be in (0, 180)");
        rays.half_height_ = std::tan(camera.fov_y_deg * kPi / 180.0 * 0.5);
    }
    if (std::isnan(camera.near) || std::isnan(camera.far) || !(camera.far > camera.near))
        return badInput("reference: camera needs near < far");
    rays.width_ = width;
    rays.height_ = height;
    rays.aspect_ = double(width) / double(height);
    rays.near_ = camera.near;
    rays.far_ = camera.far;
    return rays;
}

Ray CameraRays::ray(int i, int j) const {
    const double ndc_x = 2.0 * (i + 0.5) / width_ - 1.0;
    const double ndc_y = 1.0 - 2.0 * (j + 0.5) / height_;
    if (orthographic_) {
        return Ray{eye_ + right_ * (ndc_x * half_height_ * aspect_) +
                       true_up_ * (ndc_y * half_height_),
                   forward_};
    }
    const glm::dvec3 dir = forward_ + right_ * (ndc_x * half_height_ * aspect_) +
                           true_up_ * (ndc_y * half_height_);
    return Ray{eye_, glm::normalize(dir)};
}

double CameraRays::viewDepth(const glm::dvec3& point) const {
    return glm::dot(point - eye_, forward_);
}

glm::dvec3 CameraRays::toEye(const glm::dvec3& point) const {
    if (orthographic_) return -forward_;
    const glm::dvec3 d = eye_ - point;
    const double len2 = glm::dot(d, d);
    // A surface point at the eye itself has no direction to it; the view axis stands in.
    return len2 > kMinSquaredLength ? d / std::sqrt(len2) : -forward_;
}

// view depth = dot(origin - eye, forward) + t * dot(dir, forward); the first term is 0 for
// both projections (ortho origins lie on the eye plane), so t = depth / dot(dir, forward).
double CameraRays::tMin(const Ray& ray) const {
    return near_ / glm::dot(ray.direction, forward_);
}

double CameraRays::tMax(const Ray& ray) const {
    return far_ / glm::dot(ray.direction, forward_);
}

}  // namespace gbr::reference
