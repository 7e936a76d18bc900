// What a glTF file without a camera or lights gets (SPEC 3): the framing camera
// (scene/framing.h), the default rig (scene/default_rig.h) and `--camera`
// (scene/camera_choice.h). The framing is checked by projecting every vertex with the
// renderer's own view and projection matrices (frame/view.h), not with the framing's algebra.
#include "frame/view.h"
#include "scene/camera_choice.h"
#include "scene/default_rig.h"
#include "scene/framing.h"
#include "scene/primitives.h"

#include "test_gltf_util.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <limits>

namespace gbr::test {
namespace {

Scene sceneWith(PrimitiveKind kind, const glm::dmat4& transform) {
    Scene s;
    s.materials.push_back(Material{.name = "default"});
    s.meshes.push_back(makePrimitive(kind, defaultSegments(kind)));
    Instance inst;
    inst.transform = transform;
    s.instances.push_back(inst);
    return s;
}

// The normalised device coordinates the renderer gives every vertex: the box they span.
struct ScreenBox {
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
    double depth_lo = x_lo, depth_hi = -x_lo;  // along the view axis
};
ScreenBox project(const Scene& s, const Camera& cam, int width, int height) {
    const ViewSetup view = makeViewSetup(cam, width, height);
    ScreenBox box;
    for (const Instance& inst : s.instances)
        for (const Vertex& v : s.meshes[std::size_t(inst.mesh)].vertices) {
            const glm::dvec4 world = inst.transform * glm::dvec4(glm::dvec3(v.position), 1.0);
            const glm::dvec4 eye = view.view * world;
            const glm::dvec4 clip = view.projection * eye;
            box.x_lo = std::min(box.x_lo, clip.x / clip.w);
            box.x_hi = std::max(box.x_hi, clip.x / clip.w);
            box.y_lo = std::min(box.y_lo, clip.y / clip.w);
            box.y_hi = std::max(box.y_hi, clip.y / clip.w);
            box.depth_lo = std::min(box.depth_lo, -eye.z);
            box.depth_hi = std::max(box.depth_hi, -eye.z);
        }
    return box;
}

// The fit is exact algebra on doubles: 1e-9 is rounding, far below a pixel (1e-3 of NDC).
constexpr double kExact = 1e-9;

void expectFramed(const Scene& s, int width, int height, const std::string& label,
                  double tolerance = kExact) {
    SCOPED_TRACE(label + " at " + std::to_string(width) + "x" + std::to_string(height));
    const Camera cam = framingCamera(s, double(width) / height);
    const ScreenBox b = project(s, cam, width, height);
    // Inside the fill on both axes, touching it on one, centred on both.
    EXPECT_GE(b.x_lo, -kFramingFill - tolerance);
    EXPECT_LE(b.x_hi, kFramingFill + tolerance);
    EXPECT_GE(b.y_lo, -kFramingFill - tolerance);
    EXPECT_LE(b.y_hi, kFramingFill + tolerance);
    EXPECT_NEAR(std::max(b.x_hi, b.y_hi), kFramingFill, std::max(tolerance, 1e-6));
    EXPECT_NEAR(b.x_lo + b.x_hi, 0.0, std::max(tolerance, 1e-6));
    EXPECT_NEAR(b.y_lo + b.y_hi, 0.0, std::max(tolerance, 1e-6));
    // Nothing clipped by the near or far plane.
    EXPECT_GT(b.depth_lo, cam.near);
    EXPECT_LT(b.depth_hi, cam.far);
}

TEST(FramingCamera, FitsAndCentresEveryShapeAtEveryAspect) {
    const Scene sphere = sceneWith(PrimitiveKind::Sphere, glm::translate(glm::dmat4(1.0), {3, -2, 7}));
    const Scene rod = sceneWith(PrimitiveKind::Cube, glm::scale(glm::dmat4(1.0), {10, 1, 1}));
    const Scene tower = sceneWith(PrimitiveKind::Cylinder, glm::scale(glm::dmat4(1.0), {1, 8, 1}));
    const Scene board = sceneWith(PrimitiveKind::Cube, glm::scale(glm::dmat4(1.0), {4, 3, 0.05}));
    for (auto [w, h] : {std::pair{1920, 1080}, {512, 512}, {300, 900}})
        for (const auto& [name, s] : {std::pair<const char*, const Scene*>{"sphere", &sphere},
                                      {"rod", &rod}, {"tower", &tower}, {"board", &board}})
            expectFramed(*s, w, h, name);
}

// Far from the origin and tiny: the framing works relative to the model's centre. A double
// at 3e5 rounds by 6e-11, which is 1e-7 of the 1e-3 model: the tolerance.
TEST(FramingCamera, TinyModelFarFromTheOrigin) {
    const Scene s = sceneWith(PrimitiveKind::Torus, glm::scale(glm::translate(glm::dmat4(1.0), {1e5, 2e4, -3e5}),
                                                               glm::dvec3(1e-3)));
    expectFramed(s, 960, 540, "torus", 1e-6);
}

TEST(FramingCamera, SolidsSeenFromTheFrontRightFlatModelsFromTheFront) {
    const Camera solid = framingCamera(sceneWith(PrimitiveKind::Cube, glm::dmat4(1.0)), 16.0 / 9.0);
    const Camera flat = framingCamera(
        sceneWith(PrimitiveKind::Cube, glm::scale(glm::dmat4(1.0), {2, 1, 0.1})), 16.0 / 9.0);
    // forward = -(sin az cos el, sin el, cos az cos el)
    const double el = glm::radians(kFramingElevationDeg), az = glm::radians(kFramingAzimuthDeg);
    EXPECT_NEAR(solid.forward.x, -std::sin(az) * std::cos(el), kExact);
    EXPECT_NEAR(solid.forward.y, -std::sin(el), kExact);
    EXPECT_NEAR(flat.forward.x, 0.0, kExact);
    EXPECT_NEAR(flat.forward.z, -std::cos(el), kExact);
    EXPECT_EQ(solid.fov_y_deg, kFramingFovYDeg);
}

// An elongated model comes closer than its bounding sphere would allow: the fit is the model's.
TEST(FramingCamera, ElongatedModelFillsMoreThanItsBoundingSphere) {
    const Scene rod = sceneWith(PrimitiveKind::Cube, glm::scale(glm::dmat4(1.0), {10, 1, 1}));
    const auto bounds = sceneBounds(rod);
    ASSERT_TRUE(bounds);
    EXPECT_NEAR(bounds->radius, 0.5 * std::sqrt(102.0), kExact);
    const Camera cam = framingCamera(rod, 16.0 / 9.0);
    const double sphere_fit = bounds->radius / std::sin(glm::radians(0.5 * kFramingFovYDeg));
    EXPECT_LT(glm::length(cam.position - bounds->centre), 0.8 * sphere_fit);
}

TEST(FramingCamera, EmptySceneKeepsItsCamera) {
    Scene s;
    s.camera.position = {1, 2, 3};
    EXPECT_FALSE(sceneBounds(s));
    EXPECT_EQ(framingCamera(s, 1.0).position, glm::dvec3(1, 2, 3));
}

// The rig's lights, seen from the camera, come from where a photographer would put them, and
// stay there when the camera changes.
TEST(DefaultRig, KeyFillAndRimAroundTheCamera) {
    for (const glm::dvec3 forward : {glm::dvec3(0, 0, -1), glm::normalize(glm::dvec3(1, -0.5, 0.3))}) {
        Scene s;
        s.camera.forward = forward;
        s.camera.up = {0, 1, 0};
        s.lights.push_back(Light{});  // replaced
        applyDefaultRig(s);
        ASSERT_EQ(s.lights.size(), 3u);
        EXPECT_TRUE(s.default_lights);
        EXPECT_EQ(s.ambient, glm::dvec3(kDefaultRigAmbient));
        const glm::dvec3 right = glm::normalize(glm::cross(forward, s.camera.up));
        const glm::dvec3 up = glm::cross(right, forward);
        auto from = [&](int i) { return -s.lights[std::size_t(i)].direction; };
        for (const Light& l : s.lights) {
            EXPECT_EQ(l.type, LightType::Directional);
            EXPECT_NEAR(glm::length(l.direction), 1.0, kExact);
        }
        // key: above, left, in front (towards the eye); the strongest
        EXPECT_GT(glm::dot(from(0), up), 0.5);
        EXPECT_LT(glm::dot(from(0), right), -0.3);
        EXPECT_GT(glm::dot(from(0), -forward), 0.3);
        // fill: right, about eye height, in front; at most half the key
        EXPECT_GT(glm::dot(from(1), right), 0.5);
        EXPECT_LT(std::abs(glm::dot(from(1), up)), 0.3);
        EXPECT_GT(glm::dot(from(1), -forward), 0.3);
        EXPECT_LE(s.lights[1].intensity.r, 0.5 * s.lights[0].intensity.r);
        // rim: behind the model
        EXPECT_GT(glm::dot(from(2), forward), 0.7);
    }
}

// "Nothing is black": a surface no light reaches gets the ambient term alone, which for a
// light grey glTF material (base colour 0.8, k_ambient 0.1) must read clearly above black in
// the PNG: 0.8 x 0.1 x 1.5 = 0.12 linear is 0.38 in sRGB.
TEST(DefaultRig, AmbientAloneShowsALightGrey) {
    const double linear = 0.8 * 0.1 * kDefaultRigAmbient;
    const double srgb = 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    EXPECT_GT(srgb, 0.35);
    // ... and a surface facing the key does not clip far: k_d 0.71 (a grey plastic,
    // docs/gltf.md) x 0.8 x (key + the fill's share) + the ambient stays below 1.1.
    EXPECT_LT(0.71 * 0.8 * (kDefaultRig[0].intensity + 0.5 * kDefaultRig[1].intensity) + linear, 1.1);
}

// ------------------------------------------------------------------- --camera

// Two cameras, named, on two nodes, and the quad (0..1 in x and y at z = 0).
fs::path twoCameraFile(const TempDir& dir) {
    GltfWriter w = quadWriter();
    w.doc["cameras"] = json::array(
        {json{{"type", "perspective"}, {"name", "wide"},
              {"perspective", {{"yfov", 1.0}, {"znear", 0.1}, {"aspectRatio", 2.0}}}},
         json{{"type", "perspective"},
              {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", 1.0}}}}});
    w.node(json{{"camera", 0}, {"translation", {0.5, 0.5, 3}}});
    w.node(json{{"camera", 1}, {"translation", {0.5, 0.5, 6}}, {"name", "close-up"}});
    w.scene({0, 1, 2});
    return w.writeGlb(dir.path(), "cams");
}

TEST(CameraChoice, ByIndexByNameAndAuto) {
    TempDir dir;
    auto loaded = importFile(twoCameraFile(dir));
    ASSERT_TRUE(loaded) << loaded.error().message;
    const Scene base = *loaded;
    ASSERT_EQ(base.cameras.size(), 2u);
    EXPECT_EQ(base.cameras[0].name, "wide");
    EXPECT_EQ(base.cameras[1].name, "close-up");  // unnamed camera: its node's name
    EXPECT_EQ(base.camera.fov_y_deg, base.cameras[0].camera.fov_y_deg);  // the first by default
    EXPECT_EQ(base.image.width, 2 * base.image.height);                   // its aspect ratio
    EXPECT_TRUE(base.default_lights);

    Scene s = base;
    ASSERT_TRUE(chooseCamera(s, "", false));  // the file's choice: unchanged
    EXPECT_EQ(s.camera.position, base.camera.position);

    s = base;
    ASSERT_TRUE(chooseCamera(s, "1", false));
    EXPECT_EQ(s.camera.position, glm::dvec3(0.5, 0.5, 6));
    EXPECT_EQ(s.image.width, s.image.height) << "cameras[1] asks for a square image";

    s = base;
    ASSERT_TRUE(chooseCamera(s, "close-up", true));
    EXPECT_EQ(s.camera.position, glm::dvec3(0.5, 0.5, 6));
    EXPECT_EQ(s.image.width, base.image.width) << "--size given: the size stays";

    s = base;
    ASSERT_TRUE(chooseCamera(s, "auto", true));
    EXPECT_TRUE(s.framing_camera);
    EXPECT_EQ(s.camera.fov_y_deg, kFramingFovYDeg);
    // The rig follows: the key still comes from the camera's upper left.
    const glm::dvec3 right = glm::normalize(glm::cross(s.camera.forward, s.camera.up));
    EXPECT_LT(glm::dot(-s.lights[0].direction, right), -0.3);
}

TEST(CameraChoice, UnknownCamerasAreRefusedWithTheChoices) {
    TempDir dir;
    auto loaded = importFile(twoCameraFile(dir));
    ASSERT_TRUE(loaded);
    for (const char* bad : {"2", "Wide", "-1"}) {
        Scene s = *loaded;
        auto r = chooseCamera(s, bad, false);
        ASSERT_FALSE(r) << bad;
        EXPECT_EQ(r.error().code, ExitCode::BadInput);
        EXPECT_NE(r.error().message.find(std::string("--camera ") + bad + ": the scene has no camera"),
                  std::string::npos) << r.error().message;
        EXPECT_NE(r.error().message.find("cameras[0] 'wide', cameras[1] 'close-up', auto"),
                  std::string::npos) << r.error().message;
    }
}

// A file without a camera is framed when loaded and framed again for the final size.
TEST(CameraChoice, FramingCameraFollowsTheFinalSize) {
    TempDir dir;
    auto loaded = importFile(quadWriter().writeGlb(dir.path(), "quad"));
    ASSERT_TRUE(loaded);
    Scene s = *loaded;
    EXPECT_TRUE(s.framing_camera);
    EXPECT_TRUE(s.cameras.empty());
    s.image.width = 200;
    s.image.height = 800;  // --size 200x800: portrait
    ASSERT_TRUE(chooseCamera(s, "", true));
    const ScreenBox b = project(s, s.camera, 200, 800);
    EXPECT_NEAR(std::max(b.x_hi, b.y_hi), kFramingFill, 1e-6);
    EXPECT_LE(b.x_hi, kFramingFill + kExact) << "the square quad fits the narrow width";
    auto none = chooseCamera(s, "0", true);
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().message.find("choose one of auto (the framing camera)"), std::string::npos)
        << none.error().message;
}

// A scene file's one camera is 0; auto frames its objects.
TEST(CameraChoice, SceneFileCameraIsZero) {
    Scene s = sceneWith(PrimitiveKind::Cube, glm::dmat4(1.0));
    s.camera.position = {0, 0, 100};
    Scene kept = s;
    ASSERT_TRUE(chooseCamera(kept, "0", false));
    EXPECT_EQ(kept.camera.position, glm::dvec3(0, 0, 100));
    ASSERT_TRUE(chooseCamera(s, "auto", false));
    EXPECT_LT(glm::length(s.camera.position), 10.0);
    EXPECT_FALSE(s.default_lights) << "a scene file keeps its own lights";
    EXPECT_FALSE(chooseCamera(kept, "1", false));
}

// Issue 23, item 3: a file camera that crops the model warns once and suggests --camera auto.
Scene cubeWithFileCamera(const glm::dvec3& eye, Projection projection = Projection::Perspective) {
    Scene s = sceneWith(PrimitiveKind::Cube, glm::dmat4(1.0));
    s.source = "model.gltf";
    s.image.width = 160;
    s.image.height = 90;
    SceneCamera c;
    c.name = "file";
    c.camera.position = eye;
    c.camera.forward = glm::normalize(-eye);
    c.camera.projection = projection;
    c.camera.fov_y_deg = 45.0;
    c.camera.ortho_half_height = 1.5;
    c.camera.near = 0.05;
    c.camera.far = 100.0;
    s.cameras.push_back(c);
    s.camera = c.camera;
    s.active_camera = 0;
    return s;
}

std::size_t cropWarnings(const Scene& s) {
    return std::size_t(std::count_if(s.warnings.begin(), s.warnings.end(), [](const std::string& w) {
        return w.find("crops the model") != std::string::npos;
    }));
}

TEST(CameraCrop, FileCameraThatCropsWarnsOnceAndSuggestsAuto) {
    Scene close = cubeWithFileCamera({0.3, 0.4, 1.6});
    ASSERT_TRUE(chooseCamera(close, "", true));
    ASSERT_EQ(cropWarnings(close), 1u);
    const std::string& w = close.warnings.back();
    EXPECT_NE(w.find("model.gltf: cameras[0] 'file' crops the model: "), std::string::npos) << w;
    EXPECT_NE(w.find("outside the 160x90 image; --camera auto frames all of it"), std::string::npos) << w;

    Scene chosen = cubeWithFileCamera({0.3, 0.4, 1.6});
    ASSERT_TRUE(chooseCamera(chosen, "file", true));
    EXPECT_EQ(cropWarnings(chosen), 1u) << "a camera chosen by name is checked too";

    Scene far = cubeWithFileCamera({0.3, 0.4, 8.0});
    ASSERT_TRUE(chooseCamera(far, "", true));
    EXPECT_EQ(cropWarnings(far), 0u);

    Scene framed = cubeWithFileCamera({0.3, 0.4, 1.6});
    ASSERT_TRUE(chooseCamera(framed, "auto", true));
    EXPECT_EQ(cropWarnings(framed), 0u) << "the framing camera never crops";

    Scene inside = cubeWithFileCamera({0.1, 0.1, 0.2});
    ASSERT_TRUE(chooseCamera(inside, "", true));
    EXPECT_EQ(cropWarnings(inside), 0u) << "an eye inside the model's box is an interior view";

    Scene ortho = cubeWithFileCamera({0.0, 0.0, 5.0}, Projection::Orthographic);
    ortho.cameras[0].camera.ortho_half_height = ortho.camera.ortho_half_height = 0.3;
    ASSERT_TRUE(chooseCamera(ortho, "", true));
    EXPECT_EQ(cropWarnings(ortho), 1u) << "an orthographic view narrower than the cube";
}

// modelInFrame says "crops" exactly when the renderer's own projection puts a vertex beyond
// an image edge or outside [near, far].
TEST(CameraCrop, ModelInFrameAgreesWithTheRenderersProjection) {
    int crops = 0, fits = 0;
    for (double distance : {1.3, 1.8, 2.5, 3.2, 4.0, 6.0})
        for (double side : {0.0, 0.7, 1.5})
            for (int aspect_w : {90, 160, 320}) {
                Scene s = cubeWithFileCamera({side, 0.3, distance});
                const ScreenBox b = project(s, s.camera, aspect_w, 90);
                const bool outside = b.x_lo < -1.0 || b.x_hi > 1.0 || b.y_lo < -1.0 || b.y_hi > 1.0 ||
                                     b.depth_lo < s.camera.near || b.depth_hi > s.camera.far;
                const auto fit = modelInFrame(s, s.camera, aspect_w / 90.0);
                ASSERT_TRUE(fit);
                EXPECT_EQ(fit->crops(), outside) << "distance " << distance << " side " << side << " width " << aspect_w;
                (outside ? crops : fits)++;
            }
    EXPECT_GT(crops, 5);
    EXPECT_GT(fits, 5);
}

}  // namespace
}  // namespace gbr::test
