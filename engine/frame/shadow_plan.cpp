#include "frame/shadow_plan.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gbr {

namespace {

// The near plane of a light's view: occluders nearer the light than this are not drawn.
// Distances are stored as floats in a colour target, so the near plane only has to keep
// the depth test's ordering, which reversed-Z float depth keeps down to tiny ratios.
double lightNear(const glm::dvec3& light, const SceneBox& box) {
    const double extent = box.empty ? 1.0 : glm::length(box.centre() - light) + box.radius();
    return std::max(1e-6, 1e-5 * extent);
}

glm::dvec3 anyPerpendicular(const glm::dvec3& d) {
    return std::abs(d.y) < 0.99 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
}

// The first three rows of an affine transform (glm is column-major: m[column][row]).
void pushAffineRows(std::vector<glm::vec4>& out, const glm::dmat4& m) {
    for (int r = 0; r < 3; ++r) out.push_back(glm::vec4(glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r])));
}

}  // namespace

bool sameShadowView(const ShadowMapLayer& a, const ShadowMapLayer& b) {
    return a.size == b.size && a.axial == b.axial && a.view.view == b.view.view &&
           a.view.projection == b.view.projection;
}

std::size_t ShadowPlan::bytes() const {
    const std::size_t texels = std::size_t(array_size) * std::size_t(array_size);
    return texels * 4 * layers.size() + (layers.empty() ? 0 : texels * 4);
}

ShadowPlan planShadowMaps(std::span<const Light> lights, LightList& list, const ViewSetup& camera,
                          const SceneBox& box, std::size_t budget_bytes) {
    ShadowPlan plan;
    plan.budget_bytes = budget_bytes;
    // The casting lights and the size each gets within the budget.
    std::vector<std::size_t> casting;
    std::vector<int> sizes;
    for (std::size_t i = 0; i < list.lights.size(); ++i) {
        const Light& light = lights[list.source[i]];
        if (!light.shadow.casts || !lightKind(light.type).shadows) continue;
        casting.push_back(i);
        sizes.push_back(light.shadow.map_size);
    }
    const std::size_t counted = std::min(casting.size(), std::size_t(kMaxShadowMaps));
    std::size_t kept = counted;
    auto cost = [&] {
        int side = 0;
        std::size_t layers = 0;
        for (std::size_t k = 0; k < kept; ++k) {
            side = std::max(side, sizes[k]);
            layers += lights[list.source[casting[k]]].type == LightType::Point ? 6 : 1;
        }
        return kept == 0 ? std::size_t(0) : std::size_t(side) * std::size_t(side) * 4 * (layers + 1);
    };
    while (kept > 0 && cost() > budget_bytes) {
        const int largest = *std::max_element(sizes.begin(), sizes.begin() + std::ptrdiff_t(kept));
        if (largest > kMinShadowMapSize) {
            for (std::size_t k = 0; k < kept; ++k)
                if (sizes[k] == largest) sizes[k] /= 2;
        } else {
            --kept;
        }
    }
    for (std::size_t k = 0; k < casting.size(); ++k) {
        const int asked = lights[list.source[casting[k]]].shadow.map_size;
        const int given = k < kept ? sizes[k] : 0;
        if (given != asked) plan.cuts.push_back({list.source[casting[k]], asked, given, k >= counted});
    }

    const glm::dmat4 shading_to_world = glm::inverse(camera.worldToShading());
    for (std::size_t k = 0; k < kept; ++k) {
        const std::size_t i = casting[k];
        const std::size_t source = list.source[i];
        const Light& light = lights[source];
        ShadowMap map;
        map.light = i;
        map.scene_light = source;
        map.size = sizes[k];
        map.filter = light.shadow.filter;
        map.taps = light.shadow.filter == ShadowFilter::Pcf ? light.shadow.pcf_taps : 1;
        map.first_layer = int(plan.layers.size());
        const int size = map.size;
        // The texel's width at the receiver is footprint x (distance along the view axis) for
        // the perspective kinds and footprint itself for the orthographic one.
        double footprint = 0.0;
        double near = 0.0;
        double uv_scale = 0.0;     // the light's space to the map's NDC (perspective, orthographic)
        glm::dmat4 to_light(1.0);  // shading -> the light's space, where the distances are
        if (light.type == LightType::Point) {
            map.kind = ShadowMapKind::Cube;
            map.layers = 6;
            near = lightNear(light.position, box);
            for (int face = 0; face < 6; ++face)
                plan.layers.push_back({cubeFaceView(light.position, face, size, near,
                                                    std::numeric_limits<double>::infinity()),
                                       size, false});
            to_light = glm::translate(glm::dmat4(1.0), -light.position) * shading_to_world;
            footprint = 2.0 / size;  // a 90-degree face: 2 |major axis| / size per texel
        } else {
            Camera view;
            view.forward = light.direction;
            view.up = anyPerpendicular(light.direction);
            // One texel of margin on each side, so that the taps of a pixel at the edge of the
            // cone or the scene still read the map.
            const double margin = 1.0 + 2.0 / size;
            if (light.type == LightType::Spot) {
                map.kind = ShadowMapKind::Perspective;
                const double half = std::min(light.cutoff_deg, kMaxSpotMapHalfAngleDeg);
                const double t = std::tan(glm::radians(half)) * margin;
                view.position = light.position;
                view.fov_y_deg = 2.0 * glm::degrees(std::atan(t));
                view.near = near = lightNear(light.position, box);
                view.far = std::numeric_limits<double>::infinity();
                footprint = 2.0 * t / size;
                uv_scale = 1.0 / t;  // makeViewSetup's projection: x_ndc = x / (t (-z))
            } else {
                map.kind = ShadowMapKind::Orthographic;
                const glm::dvec3 centre = box.empty ? glm::dvec3(0.0) : box.centre();
                const double r = std::max(box.empty ? 1.0 : box.radius(), 1e-3);
                const double back = 2.0 * r;
                view.projection = Projection::Orthographic;
                view.position = centre - light.direction * back;
                view.ortho_half_height = r * margin;
                view.near = near = back - r * margin;
                view.far = back + r * margin;
                footprint = 2.0 * r * margin / size;
                uv_scale = 1.0 / (r * margin);  // x_ndc = x / half-height, a centred square
            }
            const ViewSetup v = makeViewSetup(view, size, size);
            plan.layers.push_back({v, size, map.kind == ShadowMapKind::Orthographic});
            to_light = v.view * shading_to_world;
        }
        plan.array_size = std::max(plan.array_size, size);
        const float index = float(plan.maps.size());
        list.lights[i].extras.x = index;
        pushAffineRows(plan.records, to_light);
        plan.records.push_back(
            glm::vec4(float(int(map.kind)), float(size), float(map.first_layer), float(uv_scale)));
        plan.records.push_back(glm::vec4(float(footprint), float(map.taps), float(near), 0.0f));
        plan.maps.push_back(map);
    }
    return plan;
}

}  // namespace gbr
