#include "lighting/light_volumes.h"

#include "util/pi.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace gbr {

namespace {

constexpr int kSphereSlices = 10;  // around the z axis
constexpr int kSphereStacks = 6;   // pole to pole
constexpr int kConeSides = 12;

void addTriangle(std::vector<glm::dvec3>& out, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    out.push_back(a);
    out.push_back(b);
    out.push_back(c);
}

// A UV sphere with its vertices on the unit sphere (its quads are planar trapezoids, so the
// mesh is the convex hull of its vertices), then scaled up by 1 / (the smallest distance of a
// face plane from the centre), which puts every face outside the unit ball.
std::vector<glm::dvec3> makeSphere() {
    auto at = [](int stack, int slice) {
        // The poles exactly (sin(pi) is not 0 in double): one vertex, no crack.
        if (stack == 0 || stack == kSphereStacks) return glm::dvec3(0.0, 0.0, stack == 0 ? 1.0 : -1.0);
        const double theta = kPi * double(stack) / kSphereStacks;  // from +z
        const double phi = 2.0 * kPi * double(slice % kSphereSlices) / kSphereSlices;
        return glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    };
    std::vector<glm::dvec3> out;
    for (int st = 0; st < kSphereStacks; ++st)
        for (int sl = 0; sl < kSphereSlices; ++sl) {
            const glm::dvec3 a = at(st, sl), b = at(st + 1, sl), c = at(st + 1, sl + 1), d = at(st, sl + 1);
            // Outward: going down the stack (theta up) then round (phi up) is counter-clockwise
            // seen from outside.
            if (st > 0) addTriangle(out, a, b, d);
            if (st + 1 < kSphereStacks) addTriangle(out, d, b, c);
        }
    double inradius = 1.0;
    for (std::size_t t = 0; t < out.size(); t += 3) {
        const glm::dvec3 n = glm::normalize(glm::cross(out[t + 1] - out[t], out[t + 2] - out[t]));
        inradius = std::min(inradius, glm::dot(n, out[t]));
    }
    for (glm::dvec3& v : out) v /= inradius;
    return out;
}

std::vector<glm::dvec3> makeCone() {
    // The cap polygon's inscribed circle is the unit circle: circumradius 1 / cos(pi / N).
    const double circumradius = 1.0 / std::cos(kPi / kConeSides);
    auto rim = [&](int k) {
        const double phi = 2.0 * kPi * double(k % kConeSides) / kConeSides;
        return glm::dvec3(circumradius * std::cos(phi), circumradius * std::sin(phi), 1.0);
    };
    const glm::dvec3 apex(0.0), centre(0.0, 0.0, 1.0);
    std::vector<glm::dvec3> out;
    for (int k = 0; k < kConeSides; ++k) {
        addTriangle(out, apex, rim(k + 1), rim(k));    // side, facing away from the axis
        addTriangle(out, centre, rim(k), rim(k + 1));  // cap, facing +z
    }
    return out;
}

bool finiteBelow(double v, double limit) { return std::isfinite(v) && v < limit; }

}  // namespace

const std::vector<glm::dvec3>& unitSphereProxy() {
    static const std::vector<glm::dvec3> mesh = makeSphere();
    return mesh;
}

const std::vector<glm::dvec3>& unitConeProxy() {
    static const std::vector<glm::dvec3> mesh = makeCone();
    return mesh;
}

double depthStepAt(const glm::dmat4& projection, double z) {
    // clip = P (0, 0, -z, 1); glm is column-major: P[column][row].
    const double cz = -projection[2][2] * z + projection[3][2];
    const double cw = -projection[2][3] * z + projection[3][3];
    if (cw == 0.0) return 0.0;
    const double depth = cz / cw;
    const double slope = std::abs((-projection[2][2] * cw + projection[2][3] * cz) / (cw * cw));
    if (!(slope > 0.0)) return 0.0;
    return std::abs(depth) * 0x1.0p-23 / slope;
}

LightVolume lightVolume(const LightBounds& bounds, std::uint32_t light, const glm::dmat4& projection) {
    LightVolume v{.light = light};
    if (!bounds.bounded()) {
        v.shape = bounds.reaches_nothing ? VolumeShape::None : VolumeShape::Everywhere;
        return v;
    }
    const double radius = bounds.sphere.radius;
    if (!finiteBelow(radius, kVolumeMaxExtent)) {
        v.shape = VolumeShape::Everywhere;
        return v;
    }
    // The depth step over the proxy's view-distance range (the near end clamped above 0).
    const double z_far = -bounds.sphere.centre.z + radius;
    const double z_near = std::max(-bounds.sphere.centre.z - radius, 1e-6 * std::max(z_far, 1.0));
    const double depth_step = z_far > 0.0 ? std::max(depthStepAt(projection, z_near), depthStepAt(projection, z_far)) : 0.0;
    const double pad = kVolumeRadiusPad * radius + kVolumeDistancePad * (glm::length(bounds.sphere.centre) + radius) +
                       kVolumeDepthSteps * depth_step;
    if (!finiteBelow(pad, kVolumeMaxExtent)) {
        v.shape = VolumeShape::Everywhere;
        return v;
    }
    const BoundingCone& cone = bounds.cone;
    if (bounds.has_cone && cone.sin_angle > 0.0 && cone.cos_angle > 0.0 && std::isfinite(cone.length)) {
        // The same cone moved back along its axis by pad / sin: its sides then lie `pad` outside
        // the bound's, and its cap `pad` beyond, so it holds the bound grown by `pad`.
        const double setback = pad / cone.sin_angle;
        const double length = cone.length + setback + pad;
        const double cap = length * cone.sin_angle / cone.cos_angle;
        if (finiteBelow(std::max(length, cap), kVolumeMaxExtent)) {
            const glm::dvec3 axis = glm::normalize(cone.axis);
            const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
            const glm::dvec3 u = glm::normalize(glm::cross(helper, axis));
            const glm::dvec3 w = glm::cross(axis, u);  // (u, w, axis) right-handed: det = +1
            v.shape = VolumeShape::Cone;
            v.model = glm::dmat4(glm::dvec4(u * cap, 0.0), glm::dvec4(w * cap, 0.0), glm::dvec4(axis * length, 0.0),
                                 glm::dvec4(cone.apex - axis * setback, 1.0));
            return v;
        }
    }
    const double r = radius + pad;
    v.shape = VolumeShape::Sphere;
    v.model = glm::dmat4(glm::dvec4(r, 0, 0, 0), glm::dvec4(0, r, 0, 0), glm::dvec4(0, 0, r, 0),
                         glm::dvec4(bounds.sphere.centre, 1.0));
    return v;
}

}  // namespace gbr
