// The per-frame shading origin (frame/shading_origin.h, SPEC 4.3): on the view axis at the
// nearest depth the visible geometry's boxes reach, so that no visible point is farther from
// it than from the eye; the eye itself when nothing is visible or something reaches the near
// plane.
#include "frame/shading_origin.h"
#include "lighting/light_list.h"
#include "scene/light_generator.h"
#include "scene/primitives.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace gbr {
namespace {

Scene cubes(const std::vector<glm::dvec3>& centres, double size) {
    Scene s;
    s.meshes.push_back(makePrimitive(PrimitiveKind::Cube, 1));
    for (const glm::dvec3& c : centres) {
        Instance i;
        i.mesh = 0;
        i.transform = glm::scale(glm::translate(glm::dmat4(1.0), c), glm::dvec3(size));
        s.instances.push_back(i);
    }
    return s;
}

ViewSetup lookingFrom(glm::dvec3 eye, glm::dvec3 target, double fov, double near, double far) {
    Camera c;
    c.position = eye;
    c.forward = glm::normalize(target - eye);
    c.up = {0, 1, 0};
    c.fov_y_deg = fov;
    c.near = near;
    c.far = far;
    return makeViewSetup(c, 160, 90);
}

TEST(ShadingOrigin, SitsOnTheViewAxisAtTheNearestVisibleDepth) {
    // A 2 m cube 1e4 m down the -z axis, seen through a long lens.
    const Scene s = cubes({{0, 0, -1e4}}, 2.0);
    const ViewSetup v = lookingFrom({0, 0, 0}, {0, 0, -1}, 0.02, 1e3, 1e5);
    const glm::dvec3 o = chooseShadingOrigin(s, meshBounds(s), v);
    EXPECT_EQ(o.x, 0.0);
    EXPECT_EQ(o.y, 0.0);
    EXPECT_DOUBLE_EQ(o.z, -(1e4 - 1.0)) << "the cube's front face";
}

TEST(ShadingOrigin, NoVisiblePointIsFartherFromItThanFromTheEye) {
    // Cubes scattered in front of an oblique camera, some outside the view.
    SplitMix64 random(7);
    std::vector<glm::dvec3> centres;
    for (int i = 0; i < 40; ++i)
        centres.push_back({200.0 * random.nextUnit() - 100.0, 20.0 * random.nextUnit(), -300.0 * random.nextUnit() - 50.0});
    const Scene s = cubes(centres, 3.0);
    const ViewSetup v = lookingFrom({5, 40, 30}, {0, 0, -150}, 25.0, 1.0, 1e4);
    const glm::dvec3 o = chooseShadingOrigin(s, meshBounds(s), v);
    EXPECT_LT(o.z, -1.0) << "the nearest cube is tens of metres away";
    const ViewFrustum frustum = frustumFromProjection(v.projection);
    std::size_t visible = 0;
    for (const glm::dvec3& c : centres)
        for (int k = 0; k < 200; ++k) {
            const glm::dvec3 local(random.nextUnit() - 0.5, random.nextUnit() - 0.5, random.nextUnit() - 0.5);
            const glm::dvec3 p(v.view * glm::dvec4(c + 3.0 * local, 1.0));
            if (!frustum.intersectsSphere(p, 0.0)) continue;
            ++visible;
            EXPECT_LE(glm::length(p - o), glm::length(p) * (1.0 + 1e-12));
        }
    EXPECT_GT(visible, 1000u);
}

TEST(ShadingOrigin, TheEyeWhenNothingIsVisibleOrGeometryReachesTheNearPlane) {
    const ViewSetup v = lookingFrom({0, 0, 0}, {0, 0, -1}, 40.0, 0.1, 100.0);
    const Scene behind = cubes({{0, 0, 10}}, 1.0);
    EXPECT_EQ(chooseShadingOrigin(behind, meshBounds(behind), v), glm::dvec3(0.0)) << "behind the eye";
    const Scene beyond = cubes({{0, 0, -500}}, 1.0);
    EXPECT_EQ(chooseShadingOrigin(beyond, meshBounds(beyond), v), glm::dvec3(0.0)) << "beyond the far plane";
    const Scene empty;
    EXPECT_EQ(chooseShadingOrigin(empty, meshBounds(empty), v), glm::dvec3(0.0));
    // A visible cube far away, and one straddling the near plane: the near plane's
    // clipped triangles need view space itself (shading_origin.h says why).
    const Scene straddling = cubes({{0, 0, -50}, {0, 0, -0.1}}, 1.0);
    EXPECT_EQ(chooseShadingOrigin(straddling, meshBounds(straddling), v), glm::dvec3(0.0));
    // Out of view beside the camera, it is ignored.
    const Scene aside = cubes({{0, 0, -50}, {30, 0, -0.1}}, 1.0);
    EXPECT_DOUBLE_EQ(chooseShadingOrigin(aside, meshBounds(aside), v).z, -49.5);
}

TEST(ShadingOrigin, WorldToShadingIsViewMovedByTheOrigin) {
    ViewSetup v = lookingFrom({1e6, 2, 3}, {1e6, 0, -100}, 30.0, 0.1, 1e3);
    v.shading_origin = {0, 0, -90};
    const glm::dvec3 world(1e6 + 1.0, 0.5, -95.0);
    const glm::dvec3 in_view(v.view * glm::dvec4(world, 1.0));
    const glm::dvec3 in_shading(v.worldToShading() * glm::dvec4(world, 1.0));
    EXPECT_NEAR(glm::length(in_shading - (in_view - v.shading_origin)), 0.0, 1e-9);
    EXPECT_EQ(v.eyeInShading(), glm::dvec3(0, 0, 90));
}

}  // namespace
}  // namespace gbr
