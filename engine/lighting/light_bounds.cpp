#include "lighting/light_bounds.h"

#include "util/shading_constants.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gbr {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Cones padded wider than this bound nothing a sphere does not (and past 90 degrees they
// are no longer convex), so culling falls back to the sphere.
const double kMinConeCos = std::cos(89.0 * 3.14159265358979323846 / 180.0);

double peakIntensity(const Light& light) {
    return std::max({light.intensity.r, light.intensity.g, light.intensity.b});
}

// The largest d with D(d) = max(a + b d + c d^2, 1e-8) <= target; -1 when no d >= 0 has it,
// +infinity when D never exceeds it. Written so that no intermediate overflows or cancels:
// the root of c d^2 + b d + (a - target) is 2 (target - a) / (b + sqrt(b^2 + 4 c (target - a))).
double largestDistanceWithin(const glm::dvec3& abc, double target) {
    const double a = abc.x, b = abc.y, c = abc.z;
    if (!(target >= kMinAttenuation) || target < a) return -1.0;
    if (std::isinf(target) || (b <= 0.0 && c <= 0.0)) return kInfinity;
    const double excess = target - a;
    if (c <= 0.0) return excess / b;
    const double root = std::hypot(b, 2.0 * std::sqrt(c) * std::sqrt(excess));
    return excess / (0.5 * (b + root));
}

// The smallest sphere around the sector {p : |p - apex| <= radius, angle(p - apex, axis) <=
// the half-angle}: for half-angles up to 45 degrees the apex and the rim lie on it, beyond
// that the rim's circle is its equator.
BoundingSphere sectorSphere(const glm::dvec3& apex, const glm::dvec3& axis, double cos_angle,
                            double sin_angle, double radius) {
    if (cos_angle >= sin_angle) {
        const double r = radius / (2.0 * cos_angle);
        return {apex + axis * r, r};
    }
    return {apex + axis * (radius * cos_angle), radius * sin_angle};
}

}  // namespace

double lightReach(const Light& light, double eps) {
    if (!lightKind(light.type).positioned) return kInfinity;
    double reach = kInfinity;
    if (eps > 0.0) reach = std::max(0.0, largestDistanceWithin(light.attenuation, peakIntensity(light) / eps));
    if (light.range) reach = std::min(reach, *light.range);
    return reach;
}

LightBounds lightBounds(const Light& light, double eps, const glm::dvec3& eye) {
    LightBounds bounds;
    bounds.type = light.type;
    bounds.position = light.position;
    if (!lightKind(light.type).positioned) {
        bounds.reach = kInfinity;
        bounds.sphere = {light.position, kInfinity};
        return bounds;
    }
    // 1. The cutoff, solved for an EPS lowered by the margin: where the shader's float
    //    max(intensity) / D(d_f) passes its test, the exact one exceeds EPS (1 - kFloatPad).
    const double peak = peakIntensity(light);
    double core = kInfinity;
    if (eps > 0.0) {
        core = largestDistanceWithin(light.attenuation, peak / eps * (1.0 + kFloatPad));
        if (core < 0.0 || peak <= 0.0) {
            bounds.reaches_nothing = true;
            bounds.sphere = {light.position, -1.0};
            return bounds;
        }
    } else if (peak <= 0.0) {
        // EPS 0 keeps every light, but zero intensity still adds exactly nothing anywhere.
        bounds.reaches_nothing = true;
        bounds.sphere = {light.position, -1.0};
        return bounds;
    }
    // 2. The range window is exactly zero from d_f >= range_f on.
    if (light.range) core = std::min(core, *light.range);
    // 3. From the shader's distance d_f back to the true one: float positions of the light and
    //    of the shaded point (up to 32 ulps of |p| <= |L| + d), and the rounding of length();
    //    and SPEC 4.1's on-the-point rule, d <= 1e-6 (1 + |p - e|) with |p - e| <= |L - e| + d.
    const double scale = glm::length(light.position);
    const double from_eye = glm::length(light.position - eye);
    const double slack = kFloatPad * scale + kCoincidentPad * (1.0 + from_eye + core);
    bounds.reach = core * (1.0 + kFloatPad) + slack;
    bounds.sphere = {light.position, bounds.reach};
    if (!lightKind(light.type).coned) return bounds;
    // An unbounded reach (EPS 0 without a range) would put the padded apex infinitely far
    // back (0 x inf = NaN in the axis' zero components) and lose the light everywhere: such a
    // spot is bounded by its infinite sphere alone, which every cell meets.
    if (!std::isfinite(bounds.reach)) return bounds;

    // 4. The cone: the shader's cos_phi is within ~20 ulps of the true cosine of the angle
    //    between the float difference vector and the axis; widen by kFloatPad, then move the
    //    apex back so that the widened cone also holds every point within `error` of it.
    const double cos_angle = std::cos(glm::radians(light.cutoff_deg)) - kFloatPad;
    if (cos_angle < kMinConeCos) return bounds;
    const double sin_angle = std::sqrt(std::max(0.0, 1.0 - cos_angle * cos_angle));
    const double error = kFloatPad * (scale + bounds.reach) +
                         kCoincidentPad * (1.0 + from_eye + bounds.reach);
    const double setback = error / sin_angle;
    bounds.has_cone = true;
    bounds.cone.axis = light.direction;
    bounds.cone.apex = light.position - light.direction * setback;
    bounds.cone.cos_angle = cos_angle;
    bounds.cone.sin_angle = sin_angle;
    bounds.cone.length = bounds.reach + setback;
    const BoundingSphere around_cone =
        sectorSphere(bounds.cone.apex, bounds.cone.axis, cos_angle, sin_angle, bounds.cone.length);
    if (around_cone.radius < bounds.sphere.radius) bounds.sphere = around_cone;
    return bounds;
}

glm::vec4 shaderReachSphere(const LightBounds& bounds) {
    constexpr float kFloatInfinity = std::numeric_limits<float>::infinity();
    const glm::vec3 centre(bounds.sphere.centre);
    if (bounds.reaches_nothing || bounds.sphere.radius < 0.0) return {centre, -1.0f};
    if (!std::isfinite(bounds.sphere.radius)) return {centre, kFloatInfinity};
    // The float centre is within u |c| of the true one, and the shader's difference and dot
    // product are within 6 u relative (u = 2^-24): kFloatPad covers both with room to spare.
    const double radius =
        (bounds.sphere.radius + kFloatPad * glm::length(bounds.sphere.centre)) * (1.0 + kFloatPad);
    const double squared = radius * radius;
    if (!(squared <= double(std::numeric_limits<float>::max()))) return {centre, kFloatInfinity};
    float w = float(squared);
    if (double(w) < squared) w = std::nextafter(w, kFloatInfinity);
    return {centre, w};
}

LightBounds translatedBounds(LightBounds bounds, const glm::dvec3& offset) {
    bounds.position += offset;
    bounds.sphere.centre += offset;
    bounds.cone.apex += offset;
    return bounds;
}

bool boundsContain(const LightBounds& bounds, const glm::dvec3& p) {
    if (bounds.reaches_nothing) return false;
    if (!lightKind(bounds.type).positioned) return true;
    if (!(glm::length(p - bounds.position) <= bounds.reach)) return false;
    if (!(glm::length(p - bounds.sphere.centre) <= bounds.sphere.radius)) return false;
    if (!bounds.has_cone) return true;
    const glm::dvec3 v = p - bounds.cone.apex;
    const double along = glm::dot(v, bounds.cone.axis);
    return along >= 0.0 && along <= bounds.cone.length &&
           along >= glm::length(v) * bounds.cone.cos_angle;
}

}  // namespace gbr
