#include "frame/shading_origin.h"

#include "lighting/light_list.h"

#include <algorithm>
#include <cmath>

namespace gbr {

std::vector<Box> meshBounds(const Scene& scene) {
    std::vector<Box> out(scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        for (const Vertex& v : scene.meshes[m].vertices) {
            const glm::dvec3 p(v.position);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
            out[m].min = glm::min(out[m].min, p);
            out[m].max = glm::max(out[m].max, p);
        }
    return out;
}

namespace {

// Whether the box lies entirely on the outside of one of the frustum's planes.
bool outside(const ViewFrustum& frustum, const Box& box) {
    for (const glm::dvec4& plane : frustum.planes) {
        // The corner farthest along the plane's normal.
        const glm::dvec3 n(plane);
        const glm::dvec3 corner(n.x >= 0.0 ? box.max.x : box.min.x, n.y >= 0.0 ? box.max.y : box.min.y,
                                n.z >= 0.0 ? box.max.z : box.min.z);
        if (glm::dot(n, corner) + plane.w < 0.0) return true;
    }
    return false;
}

}  // namespace

glm::dvec3 chooseShadingOrigin(const Scene& scene, std::span<const Box> mesh_bounds, const ViewSetup& view) {
    const ViewFrustum frustum = frustumFromProjection(view.projection);
    // The near plane's depth: the projection maps depth `near` to 1 (view.h), which for both
    // kinds of projection is where the frustum's near plane (z_clip = w_clip) lies.
    const glm::dvec4 near_clip = glm::inverse(view.projection) * glm::dvec4(0.0, 0.0, 1.0, 1.0);
    const double near = std::max(0.0, -near_clip.z / near_clip.w);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Instance& instance : scene.instances) {
        if (instance.mesh < 0 || std::size_t(instance.mesh) >= mesh_bounds.size()) continue;
        const Box& local = mesh_bounds[std::size_t(instance.mesh)];
        if (local.empty()) continue;
        const glm::dmat4 model_view = view.view * instance.transform;
        Box in_view;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 p(corner & 1 ? local.max.x : local.min.x, corner & 2 ? local.max.y : local.min.y,
                               corner & 4 ? local.max.z : local.min.z);
            const glm::dvec3 q(model_view * glm::dvec4(p, 1.0));
            in_view.min = glm::min(in_view.min, q);
            in_view.max = glm::max(in_view.max, q);
        }
        if (in_view.empty() || outside(frustum, in_view)) continue;  // NaN transforms fall out here too
        // Something may cross the near plane: the eye's own origin (see the header).
        if (-in_view.max.z <= near) return glm::dvec3(0.0);
        nearest = std::min(nearest, -in_view.max.z);
    }
    if (!std::isfinite(nearest)) return glm::dvec3(0.0);
    return {0.0, 0.0, -nearest};
}

}  // namespace gbr
