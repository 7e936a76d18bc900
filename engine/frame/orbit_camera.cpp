#include "frame/orbit_camera.h"

#include "util/pi.h"

#include <glm/gtx/rotate_vector.hpp>

#include <algorithm>
#include <cmath>

namespace gbr {

namespace {

constexpr double kPoleMargin = kPi / 180.0;  // 1 degree

glm::dvec3 rightOf(const Camera& c) { return glm::normalize(glm::cross(c.forward, c.up)); }

}  // namespace

double orbitRadiansPerPixel(int height_px) { return kPi / double(std::max(height_px, 1)); }

void orbitCamera(Camera& camera, const glm::dvec3& pivot, double yaw, double pitch) {
    const glm::dvec3 up = glm::normalize(camera.up);
    // Elevation of forward from up in [0, pi]; keep it within the margin of both poles.
    const double elevation = std::acos(std::clamp(glm::dot(camera.forward, up), -1.0, 1.0));
    const double target = std::clamp(elevation - pitch, kPoleMargin, kPi - kPoleMargin);
    pitch = elevation - target;
    const glm::dvec3 right = rightOf(camera);
    glm::dvec3 offset = camera.position - pivot;
    glm::dvec3 forward = camera.forward;
    // Pitch about right first (right is still horizontal), then yaw about up.
    offset = glm::rotate(offset, pitch, right);
    forward = glm::rotate(forward, pitch, right);
    offset = glm::rotate(offset, yaw, up);
    forward = glm::rotate(forward, yaw, up);
    camera.position = pivot + offset;
    camera.forward = glm::normalize(forward);
}

void panCamera(Camera& camera, glm::dvec3& pivot, double dx, double dy, int height_px) {
    const glm::dvec3 right = rightOf(camera);
    const glm::dvec3 screen_up = glm::cross(right, camera.forward);
    const double h = double(std::max(height_px, 1));
    double metres_per_pixel = 0.0;
    if (camera.projection == Projection::Orthographic) {
        metres_per_pixel = 2.0 * camera.ortho_half_height / h;
    } else {
        const double depth = std::max(glm::dot(pivot - camera.position, camera.forward), camera.near);
        metres_per_pixel = 2.0 * depth * std::tan(0.5 * camera.fov_y_deg * kPi / 180.0) / h;
    }
    // The scene follows the cursor: the camera moves the other way (y runs down the screen).
    const glm::dvec3 move = (-dx * right + dy * screen_up) * metres_per_pixel;
    camera.position += move;
    pivot += move;
}

void zoomCamera(Camera& camera, const glm::dvec3& pivot, double steps, double scene_radius) {
    const double factor = std::pow(kZoomStep, steps);
    const double floor_size = 1e-4 * std::max(scene_radius, 1e-6);
    if (camera.projection == Projection::Orthographic) {
        camera.ortho_half_height = std::max(camera.ortho_half_height * factor, floor_size);
        return;
    }
    const glm::dvec3 offset = camera.position - pivot;
    const double distance = glm::length(offset);
    if (distance <= 0.0) return;
    camera.position = pivot + offset * (std::max(distance * factor, floor_size) / distance);
}

}  // namespace gbr
