#include "scene/gltf_lights.h"

#include "util/pi.h"

#include <cmath>
#include <numbers>

namespace gbr::gltf {

Result<void> importLight(Context& ctx, const tinygltf::Value& ext, const glm::dmat4& world,
                         const std::string& node) {
    const std::string where = node + ".extensions.KHR_lights_punctual";
    if (!ext.IsObject() || !ext.Has("light") || !ext.Get("light").IsNumber())
        return std::unexpected(ctx.error(where, "needs a light index"));
    const int index = ext.Get("light").GetNumberAsInt();
    if (index < 0 || static_cast<std::size_t>(index) >= ctx.model.lights.size())
        return std::unexpected(ctx.error(
            where + ".light", "light " + std::to_string(index) + " does not exist (the file has " +
                                  std::to_string(ctx.model.lights.size()) + ")"));
    if (ctx.scene.lights.size() >= kMaxLights)
        return std::unexpected(
            ctx.error(where, "more than " + std::to_string(kMaxLights) + " lights"));
    const auto& g = ctx.model.lights[static_cast<std::size_t>(index)];
    const std::string element =
        "extensions.KHR_lights_punctual." + indexed("lights", static_cast<std::size_t>(index));
    Light light;
    glm::dvec3 color(1.0);
    if (!g.color.empty()) {
        if (g.color.size() != 3)
            return std::unexpected(ctx.error(element + ".color", "must have 3 numbers"));
        color = glm::dvec3(g.color[0], g.color[1], g.color[2]);
    }
    if (!std::isfinite(color.r) || !std::isfinite(color.g) || !std::isfinite(color.b) ||
        glm::any(glm::lessThan(color, glm::dvec3(0.0))))
        return std::unexpected(ctx.error(element + ".color", "must be finite and >= 0"));
    if (!std::isfinite(g.intensity) || g.intensity < 0.0)
        return std::unexpected(
            ctx.error(element + ".intensity", "must be finite and >= 0, is " + num(g.intensity)));
    light.intensity = color * g.intensity;

    light.position = glm::dvec3(world[3]);
    const glm::dvec3 dir = -glm::dvec3(world[2]);
    const LightKind* kind = lightKindNamed(g.type);
    if (!kind)
        return std::unexpected(
            ctx.error(element + ".type", "'" + g.type + "' is not " + lightKindNameList()));
    light.type = kind->type;
    if (kind->aimed) {
        if (!(glm::length(dir) > 1e-12) || !std::isfinite(glm::length(dir)))
            return std::unexpected(
                ctx.error(node, "degenerate transform: no direction for " + element));
        light.direction = glm::normalize(dir);
    }
    if (kind->attenuated) {
        light.attenuation = glm::dvec3(0.0, 0.0, 1.0);  // glTF: inverse square, no offset
        // tinygltf reads an absent range as 0.
        if (g.range != 0.0) {
            if (!std::isfinite(g.range) || g.range < 0.0)
                return std::unexpected(
                    ctx.error(element + ".range", "must be > 0, is " + num(g.range)));
            light.range = g.range;
        }
    }
    if (kind->coned) {
        const double outer = g.spot.outerConeAngle, inner = g.spot.innerConeAngle;
        if (!std::isfinite(outer) || outer <= 0.0 || outer > 0.5 * kPi + 1e-9)
            return std::unexpected(ctx.error(element + ".spot.outerConeAngle",
                                             "must be in (0, pi/2], is " + num(outer)));
        if (!std::isfinite(inner) || inner < 0.0 || inner > outer)
            return std::unexpected(ctx.error(element + ".spot.innerConeAngle",
                                             "must be in [0, outerConeAngle], is " + num(inner)));
        light.cutoff_deg = std::min(outer * 180.0 / kPi, 90.0);
        light.inner_deg = inner * 180.0 / kPi;
    }
    ctx.scene.lights.push_back(light);
    return {};
}

}  // namespace gbr::gltf
