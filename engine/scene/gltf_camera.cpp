#include "scene/gltf_camera.h"

#include "util/pi.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gbr::gltf {
namespace {

bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

void applyCameraAspect(Context& ctx, const SceneCamera& camera) {
    if (!camera.aspect || !finitePositive(*camera.aspect)) return;
    const double width = std::round(ctx.scene.image.height * *camera.aspect);
    ctx.scene.image.width = static_cast<int>(std::clamp(width, 1.0, double(kMaxImageSide)));
    ctx.note("image width " + std::to_string(ctx.scene.image.width) +
             " follows the aspect ratio of " + indexed("cameras", std::size_t(camera.index)) +
             " (--size overrides it)");
}

Result<SceneCamera> importCamera(const Context& ctx, int index, const glm::dmat4& world,
                                 int node_index) {
    const std::string node = indexed("nodes", static_cast<std::size_t>(node_index));
    if (index < 0 || static_cast<std::size_t>(index) >= ctx.model.cameras.size())
        return std::unexpected(
            ctx.error(node + ".camera", "camera " + std::to_string(index) + " does not exist"));
    const auto& c = ctx.model.cameras[static_cast<std::size_t>(index)];
    const std::string element = indexed("cameras", static_cast<std::size_t>(index));
    SceneCamera out;
    out.index = index;
    out.name = !c.name.empty() ? c.name : ctx.model.nodes[static_cast<std::size_t>(node_index)].name;
    Camera& cam = out.camera;
    const glm::dvec3 position(world[3]);
    const glm::dvec3 forward = -glm::dvec3(world[2]);
    const glm::dvec3 up = glm::dvec3(world[1]);
    if (!(glm::length(forward) > 1e-12) || !(glm::length(up) > 1e-12) ||
        !(glm::length(glm::cross(forward, up)) > 1e-12))
        return std::unexpected(
            ctx.error(node, "the transform of the node carrying " + element + " is degenerate"));
    cam.position = position;
    cam.forward = glm::normalize(forward);
    // Gram-Schmidt: a sheared node transform must still give an up perpendicular to forward.
    cam.up = glm::normalize(up - cam.forward * glm::dot(cam.forward, up));

    if (c.type == "perspective") {
        const auto& p = c.perspective;
        if (!finitePositive(p.yfov) || p.yfov >= kPi)
            return std::unexpected(
                ctx.error(element + ".perspective.yfov", "must be in (0, pi), is " + num(p.yfov)));
        if (!finitePositive(p.znear))
            return std::unexpected(
                ctx.error(element + ".perspective.znear", "must be > 0, is " + num(p.znear)));
        // tinygltf gives 0 for an absent zfar: glTF's infinite projection.
        if (p.zfar != 0.0 && (!std::isfinite(p.zfar) || p.zfar <= p.znear))
            return std::unexpected(ctx.error(element + ".perspective.zfar",
                                             "must be greater than znear, is " + num(p.zfar)));
        cam.projection = Projection::Perspective;
        cam.fov_y_deg = p.yfov * 180.0 / kPi;
        cam.near = p.znear;
        cam.far = p.zfar == 0.0 ? std::numeric_limits<double>::infinity() : p.zfar;
        if (finitePositive(p.aspectRatio)) out.aspect = p.aspectRatio;
    } else if (c.type == "orthographic") {
        const auto& o = c.orthographic;
        if (!finitePositive(std::abs(o.ymag)) || !finitePositive(std::abs(o.xmag)))
            return std::unexpected(
                ctx.error(element + ".orthographic", "xmag and ymag must be finite and nonzero"));
        if (!std::isfinite(o.znear) || o.znear < 0.0 || !std::isfinite(o.zfar) || o.zfar <= o.znear)
            return std::unexpected(ctx.error(
                element + ".orthographic",
                "needs 0 <= znear < zfar, has znear " + num(o.znear) + ", zfar " + num(o.zfar)));
        cam.projection = Projection::Orthographic;
        cam.ortho_half_height = std::abs(o.ymag);
        cam.near = o.znear;
        cam.far = o.zfar;
        if (finitePositive(std::abs(o.xmag / o.ymag))) out.aspect = std::abs(o.xmag / o.ymag);
    } else {
        return std::unexpected(
            ctx.error(element + ".type", "'" + c.type + "' is not perspective or orthographic"));
    }
    return out;
}

}  // namespace gbr::gltf
