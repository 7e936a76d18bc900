// The viewer's mouse camera (SPEC 10): orbit around a pivot (left drag), pan (right drag) and
// zoom (wheel), as rigid moves of the scene's Camera in double. The pivot starts at the
// scene's centre and moves with pans. A camera nobody moved is the scene's own, bit for bit,
// so the viewer's first frame is `gbr render`'s. Plain data: no GL.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace gbr {

// Radians of orbit per framebuffer pixel of drag: a drag across the whole height turns half
// a revolution.
double orbitRadiansPerPixel(int height_px);

// Turns the camera around `pivot`: `yaw` about the camera's up axis (the world up), `pitch`
// about its right axis, both applied to the eye's offset from the pivot and to the forward
// direction, so the pivot stays on the same pixel. Pitch stops 1 degree short of the poles,
// where forward would align with up and the view would be undefined.
void orbitCamera(Camera& camera, const glm::dvec3& pivot, double yaw, double pitch);

// Moves the camera and the pivot sideways so that points at the pivot's depth follow the
// cursor: (dx, dy) framebuffer pixels, y down, on an image `height_px` high.
void panCamera(Camera& camera, glm::dvec3& pivot, double dx, double dy, int height_px);

// Wheel steps towards the pivot (> 0) or away: each step scales the eye's distance to the
// pivot (an orthographic camera's view height) by kZoomStep, never below 1e-4 of the scene's
// radius (the eye never reaches the pivot, where the orbit would lose its radius).
inline constexpr double kZoomStep = 0.9;
void zoomCamera(Camera& camera, const glm::dvec3& pivot, double steps, double scene_radius);

}  // namespace gbr
