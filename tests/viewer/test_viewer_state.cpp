// gbr view's input handling (viewer/viewer_state.h) on plain events, no window: which key does
// what (docs/viewer.md), the light count L and K reach, the strategy and layout cycles, and
// that the mouse moves the camera about the pivot as frame/orbit_camera.h does.
#include "viewer/viewer_state.h"

#include "frame/orbit_camera.h"
#include "scene/light_generator.h"
#include "scene/primitives.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace gbr {
namespace {

const PixelSize kFramebuffer{320, 180};

// One directional light, then a generator of 10 point lights; a unit cube at (0, 0.5, 0).
Scene sceneWithGenerator(bool with_generator = true) {
    Scene s;
    s.materials.push_back(Material{.name = "default"});
    s.meshes.push_back(makePrimitive(PrimitiveKind::Cube, 0));
    Instance cube;
    cube.transform[3] = glm::dvec4(0.0, 0.5, 0.0, 1.0);
    s.instances.push_back(cube);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {0.0, -1.0, 0.0};
    s.lights.push_back(sun);
    if (!with_generator) return s;
    LightGenerator g;
    g.prototype.type = LightType::Point;
    g.count = g.count_in_file = 10;
    g.seed = 7;
    g.box_min = {-2.0, 0.5, -2.0};
    g.box_max = {2.0, 1.5, 2.0};
    g.first_light = 1;
    for (const Light& l : generateLights(g)) s.lights.push_back(l);
    s.generators.push_back(g);
    return s;
}

InputEvent key(Key k) { return {.kind = InputEvent::Kind::KeyPress, .key = k}; }

TEST(ViewerState, DigitsPickTheViewsInKeyOrder) {
    const Scene scene = sceneWithGenerator();
    ViewerState state(scene, {}, DisplayView::Final);
    for (int i = 0; i < kDisplayViewCount; ++i) {
        state.handle(key(Key(int(Key::Digit1) + i)), kFramebuffer);
        EXPECT_EQ(state.view(), DisplayView(i));
        // Only the views of G-buffer layers and terms ask the frame for them.
        EXPECT_EQ(state.renderOptions().dump, i != 0);
        EXPECT_FALSE(state.renderOptions().display.has_value()) << "the loop adds the display output";
    }
}

TEST(ViewerState, LAndKDoubleAndHalveTheGeneratedLights) {
    const Scene scene = sceneWithGenerator();
    ViewerState state(scene, {}, DisplayView::Final);
    ASSERT_EQ(state.lights().size(), 11u);
    EXPECT_FALSE(state.handle(key(Key::L), kFramebuffer).has_value());
    EXPECT_EQ(state.lights().size(), 22u);
    state.handle(key(Key::L), kFramebuffer);
    EXPECT_EQ(state.lights().size(), 44u);
    state.handle(key(Key::K), kFramebuffer);
    EXPECT_EQ(state.lights().size(), 22u);
    EXPECT_EQ(state.lights()[0].type, LightType::Directional) << "single lights stay";
    for (int i = 0; i < 10; ++i) state.handle(key(Key::K), kFramebuffer);
    EXPECT_EQ(state.lights().size(), 1u) << "down to the single lights, never below";
    state.handle(key(Key::L), kFramebuffer);
    EXPECT_EQ(state.lights().size(), 2u) << "and up again from there";
}

TEST(ViewerState, LInASceneWithoutGeneratorsSaysSo) {
    const Scene scene = sceneWithGenerator(false);
    ViewerState state(scene, {}, DisplayView::Final);
    const auto message = state.handle(key(Key::L), kFramebuffer);
    ASSERT_TRUE(message.has_value());
    EXPECT_NE(message->find("no"), std::string::npos) << *message;
    EXPECT_EQ(state.lights().size(), 1u);
}

TEST(ViewerState, SCyclesEveryStrategyAndGEveryLayout) {
    const Scene scene = sceneWithGenerator();
    RenderOptions options;
    options.strategy = LightingStrategy::Forward;
    ViewerState state(scene, options, DisplayView::Final);
    const std::vector<LightingStrategy> all = knownStrategies();
    ASSERT_GE(all.size(), 3u);  // auto, forward, deferred-naive at least
    EXPECT_EQ(all.front(), LightingStrategy::Auto);
    std::vector<LightingStrategy> seen;
    for (std::size_t i = 0; i < all.size(); ++i) {
        state.handle(key(Key::S), kFramebuffer);
        seen.push_back(state.strategy());
        EXPECT_EQ(state.renderOptions().strategy, state.strategy());
    }
    EXPECT_EQ(seen.back(), LightingStrategy::Forward) << "a full cycle comes back";
    std::vector<LightingStrategy> sorted = all;
    std::sort(seen.begin(), seen.end());
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(seen, sorted) << "each strategy once";
    const GBufferLayoutKind layout = state.layout();
    for (std::size_t i = 0; i < knownLayouts().size(); ++i) state.handle(key(Key::G), kFramebuffer);
    EXPECT_EQ(state.layout(), layout);
}

TEST(ViewerState, SpaceF12EscapeAndQ) {
    const Scene scene = sceneWithGenerator();
    ViewerState state(scene, {}, DisplayView::Final);
    EXPECT_FALSE(state.animating()) << "lights start still, so frames match gbr render";
    state.handle(key(Key::Space), kFramebuffer);
    EXPECT_TRUE(state.animating());
    state.handle(key(Key::Space), kFramebuffer);
    EXPECT_FALSE(state.animating());
    EXPECT_FALSE(state.takeScreenshotRequest());
    state.handle(key(Key::F12), kFramebuffer);
    EXPECT_TRUE(state.takeScreenshotRequest());
    EXPECT_FALSE(state.takeScreenshotRequest()) << "one screenshot per press";
    state.handle(key(Key::Other), kFramebuffer);
    EXPECT_FALSE(state.quitRequested());
    for (Key k : {Key::Escape, Key::Q}) {
        ViewerState s(scene, {}, DisplayView::Final);
        s.handle(key(k), kFramebuffer);
        EXPECT_TRUE(s.quitRequested());
    }
}

TEST(ViewerState, TheMouseMovesTheCameraAboutTheScenesCentreAndRResets) {
    Scene scene = sceneWithGenerator();
    scene.camera.position = {0.0, 2.0, 6.0};
    scene.camera.forward = glm::normalize(glm::dvec3(0.0, -1.5, -6.0));
    ViewerState state(scene, {}, DisplayView::Final);
    EXPECT_EQ(state.camera().position, scene.camera.position) << "the scene's camera until the mouse moves";
    EXPECT_EQ(state.camera().forward, scene.camera.forward);
    EXPECT_EQ(state.pivot(), glm::dvec3(0.0, 0.5, 0.0)) << "the centre of the scene's box";

    // Left drag: the orbit of orbitCamera by -d * pi / height.
    state.handle({.kind = InputEvent::Kind::Drag, .button = MouseButton::Left, .dx = 30.0, .dy = -10.0}, kFramebuffer);
    Camera expected = scene.camera;
    const double k = orbitRadiansPerPixel(kFramebuffer.height);
    orbitCamera(expected, state.pivot(), -30.0 * k, 10.0 * k);
    EXPECT_EQ(state.camera().position, expected.position);
    EXPECT_NEAR(glm::length(state.camera().position - state.pivot()), glm::length(scene.camera.position - state.pivot()),
                1e-12);
    // Right drag: the pivot moves with the camera.
    const glm::dvec3 eye = state.camera().position, pivot = state.pivot();
    state.handle({.kind = InputEvent::Kind::Drag, .button = MouseButton::Right, .dx = 5.0, .dy = 5.0}, kFramebuffer);
    EXPECT_NEAR(glm::length((state.camera().position - eye) - (state.pivot() - pivot)), 0.0, 1e-12);
    EXPECT_GT(glm::length(state.pivot() - pivot), 0.0);
    // Wheel: closer by kZoomStep per step.
    const double distance = glm::length(state.camera().position - state.pivot());
    state.handle({.kind = InputEvent::Kind::Scroll, .dy = 2.0}, kFramebuffer);
    EXPECT_NEAR(glm::length(state.camera().position - state.pivot()), distance * kZoomStep * kZoomStep, 1e-12);
    state.handle(key(Key::R), kFramebuffer);
    EXPECT_EQ(state.camera().position, scene.camera.position);
    EXPECT_EQ(state.camera().forward, scene.camera.forward);
    EXPECT_EQ(state.pivot(), glm::dvec3(0.0, 0.5, 0.0));
}

}  // namespace
}  // namespace gbr
