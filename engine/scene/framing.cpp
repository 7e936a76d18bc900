#include "scene/framing.h"

#include "util/pi.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace gbr {
namespace {

template <class F>
void forEachWorldVertex(const Scene& scene, F&& f) {
    for (const Instance& inst : scene.instances) {
        if (inst.mesh < 0 || std::size_t(inst.mesh) >= scene.meshes.size()) continue;
        for (const Vertex& v : scene.meshes[std::size_t(inst.mesh)].vertices)
            f(glm::dvec3(inst.transform * glm::dvec4(glm::dvec3(v.position), 1.0)));
    }
}

// The shift s along axis k at which the projections (v[k] - s) / (distance - v.z) of the
// vertices v (camera-frame coordinates) have symmetric extremes, max + min = 0. That sum falls
// as s grows (every term does), is >= 0 at the smallest v[k] and <= 0 at the largest, so
// bisection between them finds it; 48 halvings leave 4e-15 of the model's extent.
double centredShift(const std::vector<glm::dvec3>& vertices, int k, double distance) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const glm::dvec3& v : vertices) {
        lo = std::min(lo, v[k]);
        hi = std::max(hi, v[k]);
    }
    for (int step = 0; step < 48 && lo < hi; ++step) {
        const double mid = 0.5 * (lo + hi);
        double most = -std::numeric_limits<double>::infinity(), least = -most;
        for (const glm::dvec3& v : vertices) {
            const double p = (v[k] - mid) / (distance - v.z);
            most = std::max(most, p);
            least = std::min(least, p);
        }
        (most + least > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

std::optional<SceneBounds> sceneBounds(const Scene& scene) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    forEachWorldVertex(scene, [&](const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    });
    if (!(lo.x <= hi.x)) return std::nullopt;
    SceneBounds s;
    s.lo = lo;
    s.hi = hi;
    s.centre = 0.5 * (lo + hi);
    double r2 = 0.0;
    forEachWorldVertex(scene, [&](const glm::dvec3& p) {
        const glm::dvec3 d = p - s.centre;
        r2 = std::max(r2, glm::dot(d, d));
    });
    s.radius = std::sqrt(r2);
    return s;
}

std::optional<ModelInFrame> modelInFrame(const Scene& scene, const Camera& camera, double aspect) {
    const auto bounds = sceneBounds(scene);
    if (!bounds || !(aspect > 0.0)) return std::nullopt;
    // The view of frame/view.h: glm::lookAt(position, position + forward, up).
    const glm::dvec3 f = glm::normalize(camera.forward);
    const glm::dvec3 r = glm::normalize(glm::cross(f, camera.up));
    const glm::dvec3 u = glm::cross(r, f);
    const bool ortho = camera.projection == Projection::Orthographic;
    const double half_y = ortho ? camera.ortho_half_height : std::tan(0.5 * camera.fov_y_deg * kPi / 180.0);
    const double half_x = half_y * aspect;
    ModelInFrame out;
    const glm::dvec3& eye = camera.position;
    out.camera_inside_bounds = glm::all(glm::greaterThanEqual(eye, bounds->lo)) &&
                               glm::all(glm::lessThanEqual(eye, bounds->hi));
    forEachWorldVertex(scene, [&](const glm::dvec3& p) {
        ++out.vertices;
        const glm::dvec3 d = p - eye;
        const double depth = glm::dot(d, f);
        if (!(depth >= camera.near) || depth > camera.far) {
            ++out.outside;
            return;
        }
        const double scale = ortho ? 1.0 : depth;
        if (std::abs(glm::dot(d, r)) > half_x * scale || std::abs(glm::dot(d, u)) > half_y * scale) ++out.outside;
    });
    return out;
}

Camera framingCamera(const Scene& scene, double aspect) {
    const auto sphere = sceneBounds(scene);
    if (!sphere || !std::isfinite(sphere->radius) || !(aspect > 0.0)) return scene.camera;
    // From above, so that a model lying in the XZ plane (TwoSidedPlane) is not seen edge-on.
    const glm::dvec3 extent = sphere->hi - sphere->lo;
    const bool flat = extent.z < kFlatDepthShare * std::max(extent.x, extent.y);
    const double az = glm::radians(flat ? 0.0 : kFramingAzimuthDeg);
    const double el = glm::radians(kFramingElevationDeg);
    const glm::dvec3 back(std::sin(az) * std::cos(el), std::sin(el),
                          std::cos(az) * std::cos(el));  // centre -> eye
    const glm::dvec3 forward = -back;
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0.0, 1.0, 0.0)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tan_y = std::tan(0.5 * kFramingFovYDeg * kPi / 180.0);
    const double tan_x = tan_y * aspect;

    // Every vertex in the camera's frame, relative to the centre: x right, y up, z towards
    // the eye.
    std::vector<glm::dvec3> vertices;
    forEachWorldVertex(scene, [&](const glm::dvec3& p) {
        const glm::dvec3 d = p - sphere->centre;
        vertices.emplace_back(glm::dot(d, right), glm::dot(d, up), glm::dot(d, back));
    });
    // The eye sits at centre + d back + sx right + sy up and looks along `forward`. A vertex
    // at depth d - z projects inside the fill f when |x - sx| <= f tan_x (d - z), i.e.
    //     (x + f tan_x z) - f tan_x d  <=  sx  <=  (x - f tan_x z) + f tan_x d.
    // With A = max over vertices of (x + f tan_x z) and B = min of (x - f tan_x z), some sx
    // fits every vertex exactly when d >= (A - B) / (2 f tan_x); the same holds for y. The
    // closest d meeting both axes makes the model touch the fill on its limiting axis: a
    // sphere gets exactly the sphere's fit to the aspect, and an elongated model comes closer
    // than its bounding sphere would allow and still shows whole.
    const double fx = kFramingFill * tan_x, fy = kFramingFill * tan_y;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double ax = -kInf, bx = kInf, ay = -kInf, by = kInf, z_max = -kInf;
    for (const glm::dvec3& v : vertices) {
        ax = std::max(ax, v.x + fx * v.z);
        bx = std::min(bx, v.x - fx * v.z);
        ay = std::max(ay, v.y + fy * v.z);
        by = std::min(by, v.y - fy * v.z);
        z_max = std::max(z_max, v.z);
    }
    // The nearest vertex keeps a depth of its own (a model with no extent across the view,
    // a point or a segment along it, would otherwise put the eye on it).
    const double distance = std::max({(ax - bx) / (2.0 * fx), (ay - by) / (2.0 * fy),
                                      z_max + 0.1 * std::max(sphere->radius, 1e-12)});
    // On the limiting axis (A + B) / 2 is the one shift that fits; on the other it lies in
    // the range that fits but centres the fill's bounds rather than the model's projection.
    // The shift at which the projection's extremes are symmetric is exact on both (on the
    // limiting axis it is the same one).
    const double sx = centredShift(vertices, 0, distance);
    const double sy = centredShift(vertices, 1, distance);
    const glm::dvec3 eye = sphere->centre + back * distance + right * sx + up * sy;
    double near_depth = kInf, far_depth = 0.0;
    for (const glm::dvec3& v : vertices) {
        near_depth = std::min(near_depth, distance - v.z);
        far_depth = std::max(far_depth, distance - v.z);
    }

    Camera cam;
    cam.projection = Projection::Perspective;
    cam.fov_y_deg = kFramingFovYDeg;
    cam.position = eye;
    cam.forward = forward;
    cam.up = glm::dvec3(0.0, 1.0, 0.0);
    // Margins on both sides of the model's depth range (reversed-Z float depth keeps the
    // precision of a small near plane).
    cam.near = std::max(0.5 * near_depth, 1e-6 * distance);
    cam.far = 2.0 * far_depth;
    return cam;
}

}  // namespace gbr
