// The `image` and `camera` sections of gbr-scene/1 (SPEC 2).
#include "scene/scene_json_sections.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gbr::scene_json {
namespace {

Result<Tonemap> readTonemap(const Node& node) {
    GBR_TRY_ASSIGN(const std::string name, readString(node));
    if (name == "clamp") return Tonemap::Clamp;
    if (name == "reinhard") return Tonemap::Reinhard;
    if (name == "aces") return Tonemap::Aces;
    return node.error("unknown tonemap '" + name + "' (expected clamp, reinhard or aces)");
}

Result<Outline> readOutline(const Node& node) {
    GBR_TRY(checkObject(node, {"width_px", "color"}));
    Outline outline;
    if (auto width = node.find("width_px")) {
        const Interval positive_up_to_image{0.0, double(kMaxImageSide), true, false};
        GBR_TRY_ASSIGN(outline.width_px, readNumber(*width, positive_up_to_image));
    }
    if (auto color = node.find("color")) {
        GBR_TRY_ASSIGN(outline.color, readVec3(*color, closed(0.0, 1.0)));
    }
    return outline;
}

Result<double> readFar(const Node& node) {
    if (node.json().is_string()) {
        if (node.json().get<std::string>() == "infinite") return std::numeric_limits<double>::infinity();
        return node.error("expected a number or \"infinite\", got '" + node.json().get<std::string>() + "'");
    }
    if (!node.json().is_number())
        return node.error("expected a number or \"infinite\", got " + describeType(node.json()));
    return readNumber(node);
}

}  // namespace

Result<void> readImage(const Node& node, ImageSettings& image) {
    GBR_TRY(checkObject(node, {"width", "height", "background", "tonemap", "exposure", "outline"}));
    if (auto width = node.find("width")) {
        GBR_TRY_ASSIGN(image.width, readInteger(*width, 1, kMaxImageSide));
    }
    if (auto height = node.find("height")) {
        GBR_TRY_ASSIGN(image.height, readInteger(*height, 1, kMaxImageSide));
    }
    if (auto background = node.find("background")) {
        GBR_TRY_ASSIGN(image.background, readVec3(*background, atLeast(0.0)));
    }
    if (auto tonemap = node.find("tonemap")) {
        GBR_TRY_ASSIGN(image.tonemap, readTonemap(*tonemap));
    }
    if (auto exposure = node.find("exposure")) {
        GBR_TRY_ASSIGN(image.exposure, readNumber(*exposure, above(0.0)));
    }
    if (auto outline = node.find("outline")) {
        GBR_TRY_ASSIGN(image.outline, readOutline(*outline));
    }
    return {};
}

Result<void> readCamera(const Node& node, Camera& camera) {
    GBR_TRY(checkObject(node, {"position", "target", "direction", "up", "fov_y_deg", "near", "far"}));
    if (auto position = node.find("position")) {
        GBR_TRY_ASSIGN(camera.position, readVec3(*position));
    }

    const auto target = node.find("target");
    const auto direction = node.find("direction");
    if (target && direction) return direction->error("give either target or direction, not both");
    if (direction) {
        GBR_TRY_ASSIGN(camera.forward, readDirection(*direction));
    } else {
        glm::dvec3 look_at{0.0};
        if (target) {
            GBR_TRY_ASSIGN(look_at, readVec3(*target));
        }
        const glm::dvec3 towards = look_at - camera.position;
        if (towards == glm::dvec3(0.0)) {
            const std::string where = target ? target->path() : node.childPath("position");
            return errorAt(node.file(), where,
                           "the camera position and target are the same point " + formatVec3(look_at));
        }
        const double largest = std::max({std::abs(towards.x), std::abs(towards.y), std::abs(towards.z)});
        camera.forward = glm::normalize(towards / largest);
    }

    if (auto up = node.find("up")) {
        GBR_TRY_ASSIGN(camera.up, readDirection(*up));
    }
    // A near-parallel up leaves the image's x axis, cross(forward, up), undefined.
    if (glm::length(glm::cross(camera.forward, camera.up)) < 1e-6) {
        const std::string where = node.find("up") ? node.childPath("up") : node.path();
        return errorAt(node.file(), where,
                       "up " + formatVec3(camera.up) + " is parallel to the view direction " +
                           formatVec3(camera.forward));
    }

    if (auto fov = node.find("fov_y_deg")) {
        GBR_TRY_ASSIGN(camera.fov_y_deg, readNumber(*fov, Interval{0.0, 180.0, true, true}));
    }
    if (auto near = node.find("near")) {
        GBR_TRY_ASSIGN(camera.near, readNumber(*near, above(0.0)));
    }
    if (auto far = node.find("far")) {
        GBR_TRY_ASSIGN(camera.far, readFar(*far));
    }
    if (!(camera.far > camera.near)) {
        const std::string where = node.find("far") ? node.childPath("far") : node.childPath("near");
        return errorAt(node.file(), where,
                       "far (" + formatNumber(camera.far) + ") must be greater than near (" +
                           formatNumber(camera.near) + ")");
    }
    return {};
}

}  // namespace gbr::scene_json
