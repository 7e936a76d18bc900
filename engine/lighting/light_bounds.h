// Where a light can reach, as shapes a culler tests: the cutoff radius of SPEC 4.4 (capped by
// `range`), solved in double and padded so that CPU culling and the shader's float cutoff test
// never disagree. The contract: wherever a point lies outside a light's bounds, the shader's
// own test (shaders/common/shading.glsl, addLocalLight and spotCone) gives that light exactly
// zero, and its exact contribution is below EPS. docs/light-culling.md derives the padding.
// Plain data: no GL.
#pragma once

#include "scene/scene.h"
#include "util/shading_constants.h"

#include <glm/glm.hpp>

namespace gbr {

// The unpadded reach: the distance beyond which max(intensity) / D(d) < eps (SPEC 4.4), capped
// by `range`. +infinity when the light never falls below eps (eps = 0 or no distance falloff
// and no range); 0 when it is below eps everywhere. Directional lights: +infinity.
double lightReach(const Light& light, double eps);

// The relative margin of every padding: 64 float ulps (u = 2^-24 each). The shader's error in
// each quantity it compares is at most about 12 u (docs/light-culling.md counts them), so the
// margin holds with a factor of 5 to spare and costs nothing measurable (4e-6 of the radius).
inline constexpr double kFloatPad = 64.0 * 0x1.0p-24;
// SPEC 4.1 lets a light within 1e-6 (1 + |p - e|) of the shaded point count as lying on it
// (l = -n, D = D(0)), whatever side of the cone it is on: the bounds grow by that much too, so
// a shader that implements the rule stays inside them.
inline constexpr double kCoincidentPad = kOnThePoint;

// A sphere; radius +infinity means everywhere, and radius < 0 means nowhere.
struct BoundingSphere {
    glm::dvec3 centre{0.0};
    double radius = 0.0;
};

// A spot cone that contains every point the shader can light, with a flat cap: points p with
// dot(p - apex, axis) in [0, length] and angle(p - apex, axis) <= the half-angle. The apex
// sits a little behind the light and the angle is a little wider than the cutoff (padding).
struct BoundingCone {
    glm::dvec3 apex{0.0};
    glm::dvec3 axis{0.0, 0.0, -1.0};  // unit, the spot's direction of travel
    double cos_angle = 0.0;           // cos and sin of the padded half-angle
    double sin_angle = 1.0;
    double length = 0.0;              // along the axis from the apex; may be +infinity
    // Radius of the cap, length * tan(angle): what a cone proxy mesh (volumes) must reach.
    double capRadius() const { return length * sin_angle / cos_angle; }
};

struct LightBounds {
    LightType type = LightType::Point;
    // The shader rejects the light at every point (zero intensity, or below EPS even at the
    // light). Then sphere.radius is -1 and the light belongs in no tile or cluster.
    bool reaches_nothing = false;
    glm::dvec3 position{0.0};  // the light, in the space the bounds were made in
    double reach = 0.0;        // padded distance bound; +infinity when unbounded
    // Every point the light may reach. Point: (position, reach). Spot: the smallest of that
    // sphere and the bounding sphere of the padded cone, so always at most `reach` in radius.
    BoundingSphere sphere;
    // Spot lights whose padded half-angle is below 89 degrees; a wider cone bounds nothing
    // a sphere does not, and culling uses the sphere alone.
    bool has_cone = false;
    BoundingCone cone;
    // Directional lights are unbounded and never binned.
    bool bounded() const { return lightKind(type).positioned && !reaches_nothing; }
};

// `light` must already be in the space the shader lights in (shading space, frame/view.h):
// the padding grows with |position| there, since that is the scale of the float rounding of
// the positions the shader subtracts, and with the light's distance from `eye` (the eye in
// that space), the scale of SPEC 4.1's on-the-point rule. `direction` must be unit length.
LightBounds lightBounds(const Light& light, double eps, const glm::dvec3& eye = glm::dvec3(0.0));

// The same bounds moved by `offset` (every point of them, exactly in double): bounds made in
// shading space, handed to culling in view space.
LightBounds translatedBounds(LightBounds bounds, const glm::dvec3& offset);

// The bounds as the shaders' reach test reads them (LightList::reach_spheres): xyz the
// sphere's centre as float, w its squared radius widened for the rounding of that centre and
// of the shader's float dot(p - c, p - c), then rounded up to a float. So wherever the shader
// finds dot(p - c, p - c) > w, p lies outside the bounds and the light adds exactly zero
// there: the test skips only work whose result is zero. w is +infinity for unbounded lights
// (directional, EPS 0 without a range) and -1 for lights that reach nothing.
glm::vec4 shaderReachSphere(const LightBounds& bounds);

// Whether p (in the same space) is inside the bounds: the point-wise test that the culler's
// tile and cluster tests approximate conservatively (used by tests).
bool boundsContain(const LightBounds& bounds, const glm::dvec3& p);

}  // namespace gbr
