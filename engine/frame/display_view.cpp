#include "frame/display_view.h"

#include <algorithm>

namespace gbr {

const std::vector<std::string>& displayViewNames() {
    static const std::vector<std::string> kNames = {"final",   "albedo",  "normals",  "positions", "depth",
                                                    "ambient", "diffuse", "specular", "lights",    "shadowed"};
    return kNames;
}

const char* displayViewName(DisplayView view) {
    const int i = int(view);
    return i >= 0 && i < kDisplayViewCount ? displayViewNames()[std::size_t(i)].c_str() : "?";
}

std::optional<DisplayView> displayViewFromName(std::string_view name) {
    for (int i = 0; i < kDisplayViewCount; ++i)
        if (displayViewNames()[std::size_t(i)] == name) return DisplayView(i);
    return std::nullopt;
}

bool displayViewNeedsGBuffer(DisplayView view) { return view != DisplayView::Final; }

DisplayMapping displayMappingFor(const SceneBox& box, const Camera& camera, std::size_t light_count) {
    DisplayMapping m;
    m.box_min = box.min;
    m.box_max = box.max;
    const double r = box.radius();
    const double centre_depth = glm::dot(box.centre() - camera.position, glm::normalize(camera.forward));
    m.depth_near = std::max(camera.near, centre_depth - r);
    m.depth_far = centre_depth + r;
    if (!(m.depth_far > m.depth_near)) m.depth_far = m.depth_near + std::max(r, camera.near);
    m.light_scale = double(std::max<std::size_t>(light_count, 1));
    return m;
}

}  // namespace gbr
