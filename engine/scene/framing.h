// The framing camera (SPEC 3): what renders a glTF file without a camera, and any scene with
// `--camera auto`. It looks at the model from 20 degrees above its front (+Z, glTF's "front"
// of an asset), turned 30 degrees to the right so that a solid shows its front and a side
// (a model flat along Z, a test board or a picture, is seen straight from the front), and
// comes as close as it can while every vertex projects inside the frame with a margin, so the
// model fills most of the frame, centred, whatever the image's aspect (docs/gltf.md compares
// this with the Khronos sample viewer and Filament's gltf_viewer).
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <optional>

namespace gbr {

struct SceneBounds {
    glm::dvec3 lo{0.0}, hi{0.0};  // the world-space axis-aligned box of every vertex
    glm::dvec3 centre{0.0};       // its centre
    double radius = 0.0;          // the largest distance of a vertex from `centre`
};

// Over every instance's vertices in world space; nullopt when the scene has no vertex.
std::optional<SceneBounds> sceneBounds(const Scene& scene);

inline constexpr double kFramingFovYDeg = 45.0;  // the Khronos sample viewer's default
inline constexpr double kFramingElevationDeg = 20.0;
inline constexpr double kFramingAzimuthDeg = 30.0;  // to the right of the front; 0 when flat
// "Flat along Z": the Z extent is below this share of the larger of the X and Y extents.
inline constexpr double kFlatDepthShare = 0.25;
// The model's projection reaches at most this share of the frame from the centre to each
// edge: 5% of the frame stays free on the limiting sides.
inline constexpr double kFramingFill = 0.9;

// The framing camera of `scene` for an image of `aspect` = width / height; the scene's own
// camera when it has no vertex.
Camera framingCamera(const Scene& scene, double aspect);

// How the model lies in the frame of `camera` at `aspect`: a vertex is outside when it projects
// beyond an edge of the image (|x| or |y| > 1 in normalised device coordinates) or lies
// before the near or beyond the far plane. Every vertex of every instance, in world space, as
// sceneBounds; nullopt when the scene has no vertex.
struct ModelInFrame {
    std::size_t vertices = 0;
    std::size_t outside = 0;
    bool camera_inside_bounds = false;  // the eye lies within the model's box: an interior view
    bool crops() const { return outside > 0; }
};
std::optional<ModelInFrame> modelInFrame(const Scene& scene, const Camera& camera, double aspect);

}  // namespace gbr
