// What a frame presented on the GPU shows (gbr view, SPEC 10): the final image or one of the
// debug views, and the numbers their display mappings need. docs/viewer.md defines every
// mapping; shaders/tonemap.frag and shaders/debug_view.frag implement them. Plain data: no GL.
#pragma once

#include "frame/scene_box.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gbr {

// In key order: key 1 is Final, ..., key 9 is LightCount, key 0 Shadowed (SPEC 7's `shadowed`:
// the shadow-casting lights that reach a pixel but are occluded there).
enum class DisplayView { Final, Albedo, Normals, Positions, Depth, Ambient, Diffuse, Specular, LightCount, Shadowed };

inline constexpr int kDisplayViewCount = 10;

const char* displayViewName(DisplayView view);  // "final", "albedo", ..., "lights"
std::optional<DisplayView> displayViewFromName(std::string_view name);
const std::vector<std::string>& displayViewNames();  // in key order
// Whether the view shows something only a G-buffer frame has (the decoded layers, the
// lighting terms): every view but Final.
bool displayViewNeedsGBuffer(DisplayView view);

// The scale of the positions, depth and light-count views, chosen by the caller (the viewer
// derives it from the scene's bounding box and the camera; docs/viewer.md).
struct DisplayMapping {
    glm::dvec3 box_min{-1.0};  // positions: (P - box_min) / (box_max - box_min) per axis
    glm::dvec3 box_max{1.0};
    double depth_near = 0.1;  // depth: 1 at depth_near, 0 at depth_far (view-axis distance)
    double depth_far = 10.0;
    double light_scale = 1.0;  // lights: the count shown at the top of the colour ramp
};

// The viewer's scales (docs/viewer.md): positions over the scene's box; depth from the
// nearest to the farthest view-axis distance of the box's bounding sphere (the near end no
// closer than the camera's near plane; a sphere behind it gets a range of its radius beyond
// the near plane); lights up to the frame's light count (at least 1).
DisplayMapping displayMappingFor(const SceneBox& box, const Camera& camera, std::size_t light_count);

// A frame that ends on the GPU: the view, tonemapped or mapped into an 8-bit target, then
// presented (blitted into the window's default framebuffer) instead of read back.
struct DisplayOutput {
    DisplayView view = DisplayView::Final;
    DisplayMapping mapping;
    bool to_window = true;  // false: no default framebuffer (headless tests), only the target
    bool capture = false;   // read the presented pixels back (screenshots)
};

// The colour legend of the light-count view, in pixels from the image's bottom-left corner
// (GL's window coordinates): a dark box the full width of the image, kLegendHeight high, with
// the ramp in a bar inset by kLegendMargin and labels (0, the middle and light_scale, 10
// pixels high) above it. Images smaller than kLegendMinWidth x kLegendMinHeight get no legend.
inline constexpr int kLegendHeight = 28;
inline constexpr int kLegendMargin = 8;
inline constexpr int kLegendBarBottom = 4;
inline constexpr int kLegendBarHeight = 10;
inline constexpr int kLegendLabelBottom = 16;
inline constexpr int kLegendMinWidth = 64;
inline constexpr int kLegendMinHeight = 56;

}  // namespace gbr
