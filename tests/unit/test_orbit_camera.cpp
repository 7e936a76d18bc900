// The viewer's camera moves (frame/orbit_camera.h), its scene box (frame/scene_box.h) and the
// scales of its debug views (frame/display_view.h), checked against pixels computed here from
// SPEC 2's camera definition (x along cross(forward, up), rows top to bottom, pixel centres at
// +0.5), not from the renderer's matrices.
#include "frame/display_view.h"
#include "frame/orbit_camera.h"
#include "frame/scene_box.h"
#include "scene/primitives.h"
#include "util/pi.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace gbr {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 360;

// The continuous pixel position of world point x (perspective or orthographic).
glm::dvec2 pixelOf(const Camera& c, const glm::dvec3& x) {
    const glm::dvec3 f = glm::normalize(c.forward);
    const glm::dvec3 r = glm::normalize(glm::cross(f, c.up));
    const glm::dvec3 u = glm::cross(r, f);
    const glm::dvec3 v = x - c.position;
    const double aspect = double(kWidth) / kHeight;
    double sx = 0.0, sy = 0.0;
    if (c.projection == Projection::Orthographic) {
        sx = glm::dot(v, r) / (c.ortho_half_height * aspect);
        sy = glm::dot(v, u) / c.ortho_half_height;
    } else {
        const double t = std::tan(glm::radians(c.fov_y_deg) * 0.5);
        sx = glm::dot(v, r) / glm::dot(v, f) / (t * aspect);
        sy = glm::dot(v, u) / glm::dot(v, f) / t;
    }
    return {(sx * 0.5 + 0.5) * kWidth, (0.5 - sy * 0.5) * kHeight};
}

Camera offAxisCamera() {
    Camera c;
    c.position = {3.0, 2.5, 7.0};
    c.forward = glm::normalize(glm::dvec3(-0.35, -0.3, -1.0));  // not aimed at the pivot
    c.fov_y_deg = 50.0;
    return c;
}

const glm::dvec3 kPivot{0.2, 0.7, -0.4};

// 1e-9: a few double roundings of rotations and projections of numbers near 10, in pixels
// of a 360-pixel image (exact arithmetic gives 0).
constexpr double kPixelTolerance = 1e-9;

TEST(OrbitCamera, KeepsTheEyesDistanceToThePivotAndThePivotsPixel) {
    for (double yaw : {0.3, -1.2, 2.9}) {
        for (double pitch : {0.2, -0.4, 0.05}) {
            Camera c = offAxisCamera();
            const double distance = glm::length(c.position - kPivot);
            const glm::dvec2 before = pixelOf(c, kPivot);
            orbitCamera(c, kPivot, yaw, pitch);
            EXPECT_NEAR(glm::length(c.position - kPivot), distance, 1e-12 * distance);
            EXPECT_NEAR(glm::length(c.forward), 1.0, 1e-15);
            const glm::dvec2 after = pixelOf(c, kPivot);
            EXPECT_NEAR(after.x, before.x, kPixelTolerance) << "yaw " << yaw << " pitch " << pitch;
            EXPECT_NEAR(after.y, before.y, kPixelTolerance) << "yaw " << yaw << " pitch " << pitch;
        }
    }
}

TEST(OrbitCamera, YawTurnsAboutTheWorldUpAndPitchLiftsTheEye) {
    Camera c;
    c.position = {0.0, 0.0, 5.0};
    c.forward = {0.0, 0.0, -1.0};
    orbitCamera(c, glm::dvec3(0.0), -0.5 * kPi, 0.0);  // a quarter turn to the camera's left
    EXPECT_NEAR(c.position.x, -5.0, 1e-12);
    EXPECT_NEAR(c.position.z, 0.0, 1e-12);
    EXPECT_NEAR(c.forward.x, 1.0, 1e-15);
    Camera d;
    d.position = {0.0, 0.0, 5.0};
    d.forward = {0.0, 0.0, -1.0};
    orbitCamera(d, glm::dvec3(0.0), 0.0, -0.25 * kPi);  // negative pitch: the eye rises
    EXPECT_NEAR(d.position.y, 5.0 * std::sin(0.25 * kPi), 1e-12);
    EXPECT_LT(d.forward.y, 0.0) << "looks down at the pivot from above";
}

TEST(OrbitCamera, PitchStopsOneDegreeShortOfThePoles) {
    for (double pitch : {10.0, -10.0}) {
        Camera c = offAxisCamera();
        orbitCamera(c, kPivot, 0.0, pitch);
        const double elevation = std::acos(glm::dot(c.forward, glm::normalize(c.up)));
        EXPECT_NEAR(std::min(elevation, kPi - elevation), kPi / 180.0, 1e-12);
    }
}

TEST(OrbitCamera, PanMovesPointsAtThePivotsDepthWithTheCursor) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera c = offAxisCamera();
        c.projection = projection;
        c.ortho_half_height = 3.0;
        glm::dvec3 pivot = kPivot;
        // A point beside the pivot at its depth along the view axis.
        const glm::dvec3 r = glm::normalize(glm::cross(c.forward, c.up));
        const glm::dvec3 beside = kPivot + 0.8 * r + 0.3 * glm::cross(r, c.forward);
        const glm::dvec2 before = pixelOf(c, beside);
        const glm::dvec2 pivot_before = pixelOf(c, pivot);
        panCamera(c, pivot, 37.0, -12.5, kHeight);
        const glm::dvec2 after = pixelOf(c, beside);
        EXPECT_NEAR(after.x - before.x, 37.0, 1e-8);
        EXPECT_NEAR(after.y - before.y, -12.5, 1e-8);
        const glm::dvec2 pivot_after = pixelOf(c, pivot);
        EXPECT_NEAR(pivot_after.x, pivot_before.x, kPixelTolerance) << "the pivot moves with the camera";
        EXPECT_NEAR(pivot_after.y, pivot_before.y, kPixelTolerance);
    }
}

TEST(OrbitCamera, ZoomScalesTheDistanceAndKeepsThePivotsPixel) {
    Camera c = offAxisCamera();
    const double distance = glm::length(c.position - kPivot);
    const glm::dvec2 before = pixelOf(c, kPivot);
    zoomCamera(c, kPivot, 3.0, 2.0);
    EXPECT_NEAR(glm::length(c.position - kPivot), distance * std::pow(kZoomStep, 3.0), 1e-12 * distance);
    const glm::dvec2 after = pixelOf(c, kPivot);
    EXPECT_NEAR(after.x, before.x, kPixelTolerance);
    EXPECT_NEAR(after.y, before.y, kPixelTolerance);
    zoomCamera(c, kPivot, -3.0, 2.0);
    EXPECT_NEAR(glm::length(c.position - kPivot), distance, 1e-12 * distance);
    zoomCamera(c, kPivot, 1e4, 2.0);
    EXPECT_NEAR(glm::length(c.position - kPivot), 2e-4, 1e-15) << "1e-4 of the radius at least";

    Camera o = offAxisCamera();
    o.projection = Projection::Orthographic;
    o.ortho_half_height = 4.0;
    const glm::dvec3 eye = o.position;
    zoomCamera(o, kPivot, 2.0, 2.0);
    EXPECT_DOUBLE_EQ(o.ortho_half_height, 4.0 * kZoomStep * kZoomStep);
    EXPECT_EQ(o.position, eye) << "an orthographic zoom changes the view height only";
}

Scene boxedScene() {
    Scene s;
    s.materials.push_back(Material{.name = "default"});
    s.meshes.push_back(makePrimitive(PrimitiveKind::Cube, 0));  // [-0.5, 0.5]^3
    Instance big;
    big.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 2.0, 3.0)) *
                    glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, 4.0, 6.0));
    s.instances.push_back(big);
    Instance small;
    small.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(-5.0, 0.0, 0.0));
    s.instances.push_back(small);
    return s;
}

TEST(SceneBox, SpansEveryTransformedInstance) {
    const SceneBox box = sceneBox(boxedScene());
    ASSERT_FALSE(box.empty);
    EXPECT_EQ(box.min, glm::dvec3(-5.5, -0.5, -0.5));
    EXPECT_EQ(box.max, glm::dvec3(2.0, 4.0, 6.0));
    EXPECT_EQ(box.centre(), glm::dvec3(-1.75, 1.75, 2.75));
    EXPECT_TRUE(sceneBox(Scene{}).empty);
}

TEST(DisplayMapping, DepthSpansTheBoxsSphereAlongTheViewAxis) {
    SceneBox box;
    box.min = {-1.0, -1.0, -1.0};
    box.max = {1.0, 1.0, 1.0};
    box.empty = false;
    Camera c;
    c.position = {0.0, 0.0, 10.0};
    c.forward = {0.0, 0.0, -1.0};
    const double r = std::sqrt(3.0);
    DisplayMapping m = displayMappingFor(box, c, 300);
    EXPECT_NEAR(m.depth_near, 10.0 - r, 1e-12);
    EXPECT_NEAR(m.depth_far, 10.0 + r, 1e-12);
    EXPECT_EQ(m.box_min, box.min);
    EXPECT_EQ(m.box_max, box.max);
    EXPECT_EQ(m.light_scale, 300.0);
    EXPECT_EQ(displayMappingFor(box, c, 0).light_scale, 1.0) << "the scale is never 0";
    c.position = {0.0, 0.0, 0.5};  // inside the box: the near plane is the nearest depth shown
    m = displayMappingFor(box, c, 1);
    EXPECT_EQ(m.depth_near, c.near);
    EXPECT_NEAR(m.depth_far, 0.5 + r, 1e-12);
    c.position = {0.0, 0.0, -10.0};  // the box behind the camera: a range of its radius
    m = displayMappingFor(box, c, 1);
    EXPECT_EQ(m.depth_near, c.near);
    EXPECT_NEAR(m.depth_far, c.near + r, 1e-12);
}

TEST(DisplayView, NamesRoundTripInKeyOrder) {
    ASSERT_EQ(displayViewNames().size(), std::size_t(kDisplayViewCount));
    for (int i = 0; i < kDisplayViewCount; ++i) {
        const DisplayView v = DisplayView(i);
        EXPECT_EQ(displayViewFromName(displayViewName(v)), v);
        EXPECT_EQ(displayViewNeedsGBuffer(v), v != DisplayView::Final);
    }
    EXPECT_EQ(displayViewName(DisplayView::LightCount), std::string("lights"));
    EXPECT_FALSE(displayViewFromName("heatmap").has_value());
}

}  // namespace
}  // namespace gbr
