// gbr-scene/1 parsing (SPEC 2): defaults, every validation rule, message format, transforms,
// the energy rule, textures and files.
#include "scene/scene_json_reader.h"
#include "scene/scene_loader.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace gbr {
namespace {

namespace fs = std::filesystem;

Result<Scene> parse(const std::string& body, LoadOptions options = {}, fs::path base = {}) {
    const std::string text = R"({"format": "gbr-scene/1")" + (body.empty() ? "" : ", " + body) + "}";
    return parseSceneJson(text, "scene.json", base, options);
}

std::string errorOf(const std::string& body, LoadOptions options = {}) {
    auto scene = parse(body, options);
    if (scene) return "(no error)";
    EXPECT_EQ(scene.error().code, ExitCode::BadInput);
    EXPECT_EQ(scene.error().message.find('\n'), std::string::npos) << "one line per error";
    return scene.error().message;
}

Scene parseOk(const std::string& body, LoadOptions options = {}) {
    auto scene = parse(body, options);
    EXPECT_TRUE(scene.has_value()) << (scene ? "" : scene.error().message);
    return scene ? std::move(*scene) : Scene{};
}

// A scratch folder for scenes that reference files, removed afterwards.
class TempDir {
public:
    TempDir() {
        path_ = fs::temp_directory_path() /
                ("gbr_test_scene_json_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                 "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }
    fs::path write(const std::string& name, const std::string& bytes) const {
        const fs::path file = path_ / name;
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << bytes;
        return file;
    }

private:
    fs::path path_;
};

// A 2x2 RGBA PNG: red, green / blue, half-transparent white.
const unsigned char kPng2x2[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72, 0xb6, 0x0d,
    0x24, 0x00, 0x00, 0x00, 0x13, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0,
    0x1f, 0x0c, 0x81, 0x34, 0x08, 0x34, 0x00, 0x00, 0x49, 0x49, 0x09, 0x78, 0x28, 0xa0, 0xdb, 0x77,
    0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

std::string png2x2() { return std::string(reinterpret_cast<const char*>(kPng2x2), sizeof kPng2x2); }

// ---------------------------------------------------------------------------------------------
// Defaults

TEST(SceneJsonDefaults, MinimalSceneGetsSpecDefaults) {
    const Scene scene = parseOk("");
    EXPECT_EQ(scene.source, "scene.json");
    EXPECT_EQ(scene.image.width, 960);
    EXPECT_EQ(scene.image.height, 540);
    EXPECT_EQ(scene.image.background, glm::dvec3(0.0));
    EXPECT_EQ(scene.image.tonemap, Tonemap::Clamp);
    EXPECT_EQ(scene.image.exposure, 1.0);
    EXPECT_FALSE(scene.image.outline.has_value());
    EXPECT_EQ(scene.camera.position, glm::dvec3(0, 2, 6));
    const glm::dvec3 towards_origin = glm::normalize(glm::dvec3(0, -2, -6));
    EXPECT_NEAR(glm::length(scene.camera.forward - towards_origin), 0.0, 1e-15);
    EXPECT_EQ(scene.camera.up, glm::dvec3(0, 1, 0));
    EXPECT_EQ(scene.camera.fov_y_deg, 60.0);
    EXPECT_EQ(scene.camera.near, 0.1);
    EXPECT_EQ(scene.camera.far, 1000.0);
    EXPECT_EQ(scene.ambient, glm::dvec3(0.0));
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, "default");
    EXPECT_TRUE(scene.lights.empty());
    EXPECT_TRUE(scene.instances.empty());
}

TEST(SceneJsonDefaults, MaterialDefaults) {
    const Scene scene = parseOk(R"("materials": {"m": {}})");
    ASSERT_EQ(scene.materials.size(), 2u);
    for (const Material& m : scene.materials) {
        EXPECT_EQ(m.color, glm::dvec3(0.8));
        EXPECT_EQ(m.specular_color, glm::dvec3(1.0));
        EXPECT_EQ(m.k_ambient, 0.1);
        EXPECT_EQ(m.k_diffuse, 0.6);
        EXPECT_EQ(m.k_specular, 0.3);
        EXPECT_EQ(m.shininess, 12.0);
        EXPECT_EQ(m.emission, glm::dvec3(0.0));
        EXPECT_EQ(m.opacity, 1.0);
        EXPECT_FALSE(m.double_sided);
        EXPECT_EQ(m.model, ShadingModel::Phong);
        EXPECT_EQ(m.toon_bands, 4);
        EXPECT_FALSE(m.base_texture.valid());
        EXPECT_FALSE(m.transparent());
    }
    EXPECT_EQ(scene.materials[1].name, "m");
}

TEST(SceneJsonDefaults, LightDefaults) {
    const Scene scene = parseOk(R"("lights": [
        {"type": "point", "position": [1, 2, 3]},
        {"type": "spot", "position": [0, 4, 0], "direction": [0, -2, 0]},
        {"type": "directional", "direction": [0, 0, 3]}])");
    ASSERT_EQ(scene.lights.size(), 3u);
    const Light &point = scene.lights[0], &spot = scene.lights[1], &sun = scene.lights[2];
    EXPECT_EQ(point.type, LightType::Point);
    EXPECT_EQ(point.position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(point.intensity, glm::dvec3(1.0));
    EXPECT_EQ(point.attenuation, glm::dvec3(1, 0, 1));
    EXPECT_FALSE(point.range.has_value());
    EXPECT_EQ(spot.attenuation, glm::dvec3(1, 0, 0));
    EXPECT_EQ(spot.cutoff_deg, 30.0);
    EXPECT_EQ(spot.exponent, 1.0);
    EXPECT_FALSE(spot.inner_deg.has_value());
    EXPECT_EQ(spot.direction, glm::dvec3(0, -1, 0)) << "directions are stored normalised";
    EXPECT_EQ(sun.type, LightType::Directional);
    EXPECT_EQ(sun.direction, glm::dvec3(0, 0, 1));
}

TEST(SceneJsonDefaults, SpecExampleValuesAreRead) {
    const Scene scene = parseOk(R"(
      "image": {"width": 320, "height": 200.0, "background": [0.1, 0.2, 0.3], "tonemap": "aces",
                "exposure": 2, "outline": {"width_px": 2, "color": [1, 0, 0]}},
      "camera": {"position": [1, 1, 1], "direction": [0, 0, -1], "up": [0, 2, 0], "fov_y_deg": 45,
                 "near": 0.5, "far": "infinite"},
      "ambient": [0.1, 0.1, 0.1],
      "lights": [{"type": "point", "position": [0, 3, 0], "range": null},
                 {"type": "point", "position": [0, 3, 0], "range": 5},
                 {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cutoff_deg": 40,
                  "inner_deg": 25, "attenuation": [1, 0.5, 0]}])");
    EXPECT_EQ(scene.image.width, 320);
    EXPECT_EQ(scene.image.height, 200);
    EXPECT_EQ(scene.image.background, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(scene.image.tonemap, Tonemap::Aces);
    EXPECT_EQ(scene.image.exposure, 2.0);
    ASSERT_TRUE(scene.image.outline.has_value());
    EXPECT_EQ(scene.image.outline->width_px, 2.0);
    EXPECT_EQ(scene.image.outline->color, glm::dvec3(1, 0, 0));
    EXPECT_EQ(scene.camera.forward, glm::dvec3(0, 0, -1));
    EXPECT_EQ(scene.camera.up, glm::dvec3(0, 1, 0));
    EXPECT_EQ(scene.camera.near, 0.5);
    EXPECT_TRUE(std::isinf(scene.camera.far));
    EXPECT_EQ(scene.ambient, glm::dvec3(0.1));
    EXPECT_FALSE(scene.lights[0].range.has_value());
    EXPECT_EQ(scene.lights[1].range, 5.0);
    EXPECT_EQ(scene.lights[2].inner_deg, 25.0);
    EXPECT_EQ(scene.lights[2].cutoff_deg, 40.0);
    EXPECT_EQ(scene.lights[2].attenuation, glm::dvec3(1, 0.5, 0));
}

TEST(SceneJsonDefaults, CameraTargetGivesUnitForward) {
    const Scene scene = parseOk(R"("camera": {"position": [0, 0, 5], "target": [0, 0, -5]})");
    EXPECT_EQ(scene.camera.forward, glm::dvec3(0, 0, -1));
}

// ---------------------------------------------------------------------------------------------
// Materials and objects

TEST(SceneJsonMaterials, NamedMaterialsFollowTheDefaultInFileOrder) {
    const Scene scene = parseOk(R"("materials": {"zeta": {}, "alpha": {}, "mid": {"opacity": 0.5}},
        "objects": [{"mesh": "cube", "material": "alpha"}, {"mesh": "cube"},
                    {"mesh": "cube", "material": null}, {"mesh": "cube", "material": "default"}])");
    ASSERT_EQ(scene.materials.size(), 4u);
    EXPECT_EQ(scene.materials[0].name, "default");
    EXPECT_EQ(scene.materials[1].name, "zeta");
    EXPECT_EQ(scene.materials[2].name, "alpha");
    EXPECT_EQ(scene.materials[3].name, "mid");
    EXPECT_TRUE(scene.materials[3].transparent());
    ASSERT_EQ(scene.instances.size(), 4u);
    EXPECT_EQ(scene.instances[0].material(scene.meshes), 2);
    EXPECT_EQ(scene.instances[1].material(scene.meshes), 0);
    EXPECT_EQ(scene.instances[2].material(scene.meshes), 0);
    EXPECT_EQ(scene.instances[3].material(scene.meshes), 0);
}

TEST(SceneJsonObjects, IdenticalPrimitivesShareOneMesh) {
    const Scene scene = parseOk(R"("objects": [
        {"mesh": "sphere"}, {"mesh": "sphere", "segments": 32}, {"mesh": "sphere", "segments": 16},
        {"mesh": "cube"}, {"mesh": "cube"}, {"mesh": "plane", "segments": 4}])");
    ASSERT_EQ(scene.instances.size(), 6u);
    EXPECT_EQ(scene.meshes.size(), 4u);
    EXPECT_EQ(scene.instances[0].mesh, scene.instances[1].mesh) << "32 is the sphere's default";
    EXPECT_NE(scene.instances[0].mesh, scene.instances[2].mesh);
    EXPECT_EQ(scene.instances[3].mesh, scene.instances[4].mesh);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(scene.instances[std::size_t(i)].object, i);
}

TEST(SceneJsonObjects, TransformIsTranslateRotateScaleWithXThenYThenZ) {
    const Scene scene = parseOk(R"("objects": [{"mesh": "cube", "translate": [10, 20, 30],
        "rotate_deg": [90, 90, 90], "scale": [2, 3, 4]}])");
    const glm::dmat4& m = scene.instances.at(0).transform;
    // (1, 1, 1) -> scale (2, 3, 4) -> Rx(90) (2, -4, 3) -> Ry(90) (3, -4, -2)
    // -> Rz(90) (4, 3, -2) -> translate (14, 23, 28).
    const glm::dvec4 p = m * glm::dvec4(1, 1, 1, 1);
    EXPECT_NEAR(p.x, 14.0, 1e-12);
    EXPECT_NEAR(p.y, 23.0, 1e-12);
    EXPECT_NEAR(p.z, 28.0, 1e-12);
    EXPECT_EQ(p.w, 1.0);
}

TEST(SceneJsonObjects, MatrixIsColumnMajor) {
    const Scene scene = parseOk(R"("objects": [{"mesh": "cube",
        "matrix": [2,0,0,0, 0,3,0,0, 0,0,4,0, 5,6,7,1]}])");
    const glm::dvec4 p = scene.instances.at(0).transform * glm::dvec4(1, 1, 1, 1);
    EXPECT_EQ(p, glm::dvec4(7, 9, 11, 1));
}

TEST(SceneJsonObjects, MissingGltfNamesFileAndPath) {
    const std::string message = errorOf(R"("objects": [{"mesh": "cube"}, {"mesh": "models/duck.glb"}])");
    EXPECT_EQ(message.rfind("scene.json: objects[1].mesh: glTF file 'models/duck.glb' not found", 0), 0u)
        << message;
}

// ---------------------------------------------------------------------------------------------
// Lights and generators

TEST(SceneJsonLights, GeneratorExpandsReproducibly) {
    const std::string body = R"("lights": [{"type": "directional", "direction": [0, -1, 0]},
        {"generate": "spot", "count": 100, "seed": 5, "box": {"min": [-1, 0, -2], "max": [1, 3, 2]},
         "intensity": {"min": [0.1, 0.2, 0.3], "max": [0.4, 0.5, 0.6]}, "cutoff_deg": 20}])";
    const Scene a = parseOk(body), b = parseOk(body);
    ASSERT_EQ(a.lights.size(), 101u);
    for (std::size_t i = 1; i < a.lights.size(); ++i) {
        const Light& light = a.lights[i];
        EXPECT_EQ(light.position, b.lights[i].position);
        EXPECT_EQ(light.type, LightType::Spot);
        EXPECT_EQ(light.direction, glm::dvec3(0, -1, 0)) << "generated spots point down by default";
        EXPECT_EQ(light.cutoff_deg, 20.0);
        EXPECT_EQ(light.attenuation, glm::dvec3(1, 0, 0));
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(light.position, glm::dvec3(-1, 0, -2))));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(light.position, glm::dvec3(1, 3, 2))));
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(light.intensity, glm::dvec3(0.1, 0.2, 0.3))));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(light.intensity, glm::dvec3(0.4, 0.5, 0.6))));
    }
    const Scene other = parseOk(R"("lights": [{"generate": "point", "count": 3, "seed": 6,
        "box": {"min": [-1, 0, -2], "max": [1, 3, 2]}, "intensity": [0.5, 0.5, 0.5]}])");
    EXPECT_NE(other.lights[0].position, a.lights[1].position);
    EXPECT_EQ(other.lights[0].intensity, glm::dvec3(0.5));
    EXPECT_EQ(other.lights[0].attenuation, glm::dvec3(1, 0, 1));
}

TEST(SceneJsonLights, GeneratorsKeepTheirDescription) {
    const Scene scene = parseOk(R"("lights": [{"type": "point", "position": [0, 1, 0]},
        {"generate": "point", "count": 50, "seed": 3, "box": {"min": [-5, 0.5, -5], "max": [5, 1.5, 5]},
         "intensity": {"hsv": {"min": [0, 1, 0.5], "max": [360, 1, 1]}},
         "range": {"lights_per_point": 6, "floor_y": 0}, "attenuation": {"relative_to_range": [1, 0, 16]}},
        {"generate": "spot", "count": 20, "seed": 4, "box": {"min": [-5, 2, -5], "max": [5, 3, 5]}, "range": 4,
         "attenuation": {"relative_to_range": [1, 2, 0]}}])");
    ASSERT_EQ(scene.lights.size(), 71u);
    ASSERT_EQ(scene.generators.size(), 2u);
    const LightGenerator& points = scene.generators[0];
    EXPECT_EQ(points.first_light, 1u);
    EXPECT_EQ(points.count, 50u);
    EXPECT_EQ(points.count_in_file, 50u);
    EXPECT_EQ(points.seed, 3u);
    EXPECT_TRUE(points.hsv);
    ASSERT_TRUE(points.range_density.has_value());
    EXPECT_EQ(points.range_density->lights_per_point, 6.0);
    EXPECT_EQ(scene.generators[1].first_light, 51u);
    // The solved range, and the attenuation in units of it: D(range) = 1 + 16.
    const Light& first = scene.lights[1];
    ASSERT_TRUE(first.range.has_value());
    EXPECT_GT(*first.range, 0.5);
    const double r = *first.range;
    EXPECT_NEAR(first.attenuation.x + first.attenuation.y * r + first.attenuation.z * r * r, 17.0, 1e-9);
    // Saturated colours: at saturation 1 the smallest channel is 0.
    for (std::size_t i = 1; i <= 50; ++i) {
        const glm::dvec3 c = scene.lights[i].intensity;
        EXPECT_EQ(std::min({c.r, c.g, c.b}), 0.0);
        EXPECT_GE(std::max({c.r, c.g, c.b}), 0.5);
    }
    const Light& spot = scene.lights[51];
    EXPECT_EQ(*spot.range, 4.0);
    EXPECT_EQ(spot.attenuation, glm::dvec3(1, 0.5, 0));
}

TEST(SceneJsonLights, TotalLightCountIsLimited) {
    const std::string message = errorOf(R"("lights": [{"type": "point", "position": [0, 0, 0]},
        {"generate": "point", "count": 1048576, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])");
    EXPECT_EQ(message, "scene.json: lights[1].count: the scene would have 1048577 lights, more than "
                       "the limit of 1048576");
}

// ---------------------------------------------------------------------------------------------
// The energy rule

TEST(SceneJsonEnergy, SumAboveOneIsAnErrorUnlessAllowed) {
    // The ambient keeps the no-lights warning out of the count below.
    const std::string body = R"("ambient": [0.1, 0.1, 0.1],
        "materials": {"hot": {"k_ambient": 0.1, "k_diffuse": 0.6, "k_specular": 0.5}})";
    const std::string message = errorOf(body);
    EXPECT_EQ(message.rfind("scene.json: materials.hot: k_ambient 0.1 + k_diffuse 0.6 + k_specular 0.5 = 1.2 > 1", 0), 0u)
        << message;
    EXPECT_NE(message.find("--allow-energy-gain"), std::string::npos);

    const Scene allowed = parseOk(body, LoadOptions{.allow_energy_gain = true});
    EXPECT_EQ(allowed.materials.at(1).k_specular, 0.5);
    ASSERT_EQ(allowed.warnings.size(), 1u);
    EXPECT_NE(allowed.warnings[0].find("materials.hot"), std::string::npos);
}

TEST(SceneJsonEnergy, SumWithinToleranceIsAccepted) {
    parseOk(R"("materials": {"edge": {"k_ambient": 0.2, "k_diffuse": 0.5, "k_specular": 0.3000005}})");
    EXPECT_NE(errorOf(R"("materials": {"edge": {"k_ambient": 0.2, "k_diffuse": 0.5, "k_specular": 0.300002}})"),
              "(no error)");
}

TEST(SceneJsonEnergy, SingleKAboveOneOnlyWithAllowance) {
    const std::string body = R"("materials": {"m": {"k_ambient": 0, "k_diffuse": 1.5, "k_specular": 0}})";
    EXPECT_EQ(errorOf(body), "scene.json: materials.m.k_diffuse: must be in [0, 1], got 1.5");
    parseOk(body, LoadOptions{.allow_energy_gain = true});
    EXPECT_EQ(errorOf(R"("materials": {"m": {"k_diffuse": -0.1}})", LoadOptions{.allow_energy_gain = true}),
              "scene.json: materials.m.k_diffuse: must be >= 0, got -0.1");
}

// ---------------------------------------------------------------------------------------------
// Exact messages of the SPEC's examples and the most common mistakes

TEST(SceneJsonMessages, ExactText) {
    EXPECT_EQ(errorOf(R"("lights": [{"type": "point", "position": [0, 1, 0]}, {"type": "point",
        "position": [0, 1, 0]}, {"type": "directional", "direction": [0, -1, 0]},
        {"type": "point", "position": [0, 1, 0], "attenuation": [0, 0, 0]}])"),
              "scene.json: lights[3].attenuation: coefficients must be >= 0 and not all zero");
    EXPECT_EQ(errorOf(R"("materials": {"wood": {"k_diffuse": "0.6"}})"),
              "scene.json: materials.wood.k_diffuse: expected a number, got string");
    EXPECT_EQ(errorOf(R"("objects": [{"mesh": "cube"}, {"mesh": "sphre"}])"),
              "scene.json: objects[1].mesh: unknown primitive 'sphre' (did you mean 'sphere'? expected plane, cube, sphere, "
              "cylinder, torus, or a .gltf/.glb path)");
    EXPECT_EQ(errorOf(R"("objects": [{"mesh": "cube", "scal": [1, 1, 1]}])"),
              "scene.json: objects[0].scal: unknown key (did you mean 'scale'?)");
    EXPECT_EQ(errorOf(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
        "cutoff_deg": 120}])"),
              "scene.json: lights[0].cutoff_deg: must be in (0, 90], got 120");
    EXPECT_EQ(errorOf(R"("objects": [{"mesh": "cube", "material": "wod"}])"),
              "scene.json: objects[0].material: unknown material 'wod'");
    EXPECT_EQ(parseSceneJson("{}", "scene.json", {}, {}).error().message,
              "scene.json: format: required key is missing");
    EXPECT_EQ(errorOf(R"("lights": [{"type": "point"}])"),
              "scene.json: lights[0].position: required key is missing");
    EXPECT_EQ(errorOf(R"("image": {"width": 20000})"),
              "scene.json: image.width: must be an integer in 1..16384, got 20000");
}

// "Did you mean": the same name in another case first, then a name that contains what was
// typed (or is contained in it), then a typo. Before, by edit distance alone, "fov" (2 edits
// from "far", 6 from "fov_y_deg") suggested 'far', and a primitive name got no suggestion.
TEST(SceneJsonMessages, DidYouMeanPrefersCaseThenPartsThenTypos) {
    using scene_json::nearestName;
    const std::vector<std::string_view> camera = {"position", "target", "direction", "up",
                                                  "fov_y_deg", "near", "far"};
    EXPECT_EQ(nearestName("fov", camera), "fov_y_deg");
    EXPECT_EQ(nearestName("FOV_Y", camera), "fov_y_deg");
    EXPECT_EQ(nearestName("camera_position", camera), "position");
    EXPECT_EQ(nearestName("fra", camera), "far");  // a typo, no part
    EXPECT_EQ(nearestName("zoom", camera), "");    // nothing near: no guess
    EXPECT_EQ(nearestName("u", camera), "up");     // 1 edit of a 1-letter key is a typo
    const std::vector<std::string_view> primitives = {"plane", "cube", "sphere", "cylinder", "torus"};
    EXPECT_EQ(nearestName("Sphere", primitives), "sphere");
    EXPECT_EQ(nearestName("SPHERE", primitives), "sphere");
    EXPECT_EQ(nearestName("spheres", primitives), "sphere");
    EXPECT_EQ(nearestName("teapot", primitives), "");
    EXPECT_EQ(nearestName("e", primitives), "");  // too short to be a part of anything
    EXPECT_EQ(errorOf(R"("materials": {"wood": {}}, "objects": [{"mesh": "cube", "material": "Wood"}])"),
              "scene.json: objects[0].material: unknown material 'Wood' (did you mean 'wood'?)");
}

TEST(SceneJsonMessages, DeepNestingIsRefused) {
    const std::string text = R"({"format": "gbr-scene/1", "x": )" + std::string(100000, '[') +
                             std::string(100000, ']') + "}";
    auto scene = parseSceneJson(text, "scene.json", {}, {});
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().message, "scene.json: invalid JSON: nested deeper than 64 levels");
}

TEST(SceneJsonLights, LargeSeedsAreExact) {
    const Scene a = parseOk(R"("lights": [{"generate": "point", "count": 2, "seed": 18446744073709551615,
        "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])");
    EXPECT_EQ(a.lights.size(), 2u);
    const Scene b = parseOk(R"("lights": [{"generate": "point", "count": 2, "seed": 7.0,
        "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])");
    const Scene c = parseOk(R"("lights": [{"generate": "point", "count": 2, "seed": 7,
        "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])");
    EXPECT_EQ(b.lights[1].position, c.lights[1].position);
}

TEST(SceneJsonMessages, SyntaxErrorsGiveLineAndColumn) {
    auto scene = parseSceneJson("{\n  \"format\": \"gbr-scene/1\",\n  \"image\": {\"width\": 4,}\n}",
                                "scene.json", {}, {});
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().code, ExitCode::BadInput);
    EXPECT_EQ(scene.error().message.rfind("scene.json: line 3, column 24: invalid JSON: ", 0), 0u)
        << scene.error().message;
    auto truncated = parseSceneJson("{\"format\": \"gbr-", "scene.json", {}, {});
    ASSERT_FALSE(truncated);
    EXPECT_EQ(truncated.error().message.rfind("scene.json: line 1, column ", 0), 0u) << truncated.error().message;
}

// ---------------------------------------------------------------------------------------------
// Every validation rule: a body and the start of the message it must produce.

struct Rejection {
    const char* body;
    const char* message_start;  // after "scene.json: "
};

void PrintTo(const Rejection& r, std::ostream* out) { *out << r.body; }

class SceneJsonRejects : public testing::TestWithParam<Rejection> {};

TEST_P(SceneJsonRejects, WithPathAndReason) {
    const std::string message = errorOf(GetParam().body);
    const std::string expected = std::string("scene.json: ") + GetParam().message_start;
    EXPECT_EQ(message.substr(0, expected.size()), expected) << "full message: " << message;
}

const Rejection kRejections[] = {
    // top level
    {R"("formt": 1)", "formt: unknown key (did you mean 'format'?)"},
    {R"("lights": {})", "lights: expected an array, got object"},
    {R"("materials": [])", "materials: expected an object of named materials, got array"},
    {R"("ambient": [0.1, 0.1])", "ambient: expected an array of 3 numbers, got an array of 2"},
    {R"("ambient": [0.1, -0.1, 0])", "ambient: components must be >= 0"},
    {R"("ambient": [1e999, 0, 0])", "invalid JSON: number overflow parsing '1e999'"},
    // image
    {R"("image": {"width": 0})", "image.width: must be an integer in 1..16384, got 0"},
    {R"("image": {"height": 16385})", "image.height: must be an integer in 1..16384, got 16385"},
    {R"("image": {"width": 12.5})", "image.width: must be an integer in 1..16384, got 12.5"},
    {R"("image": {"width": "960"})", "image.width: expected a number, got string"},
    {R"("image": {"tonemap": "filmic"})", "image.tonemap: unknown tonemap 'filmic'"},
    {R"("image": {"exposure": 0})", "image.exposure: must be > 0, got 0"},
    {R"("image": {"background": [2, 0, -1]})", "image.background: components must be >= 0"},
    {R"("image": {"outline": {"width_px": 0}})", "image.outline.width_px: must be in (0, 16384], got 0"},
    {R"("image": {"outline": {"colour": [0, 0, 0]}})", "image.outline.colour: unknown key (did you mean 'color'?)"},
    {R"("image": {"outline": {"color": [2, 0, 0]}})", "image.outline.color: components must be in [0, 1]"},
    // camera
    {R"("camera": {"target": [0, 0, 0], "direction": [0, 0, -1]})", "camera.direction: give either target or direction, not both"},
    {R"("camera": {"position": [1, 1, 1], "target": [1, 1, 1]})", "camera.target: the camera position and target are the same point"},
    {R"("camera": {"direction": [0, 0, 0]})", "camera.direction: direction must be nonzero"},
    {R"("camera": {"direction": [0, -1, 0]})", "camera: up [0, 1, 0] is parallel to the view direction"},
    {R"("camera": {"direction": [0, 0, -1], "up": [0, 0, -3]})", "camera.up: up [0, 0, -1] is parallel"},
    {R"("camera": {"fov_y_deg": 180})", "camera.fov_y_deg: must be in (0, 180), got 180"},
    {R"("camera": {"fov_y_deg": 0})", "camera.fov_y_deg: must be in (0, 180), got 0"},
    {R"("camera": {"near": 0})", "camera.near: must be > 0, got 0"},
    {R"("camera": {"near": 10, "far": 5})", "camera.far: far (5) must be greater than near (10)"},
    {R"("camera": {"far": "forever"})", "camera.far: expected a number or \"infinite\", got 'forever'"},
    {R"("camera": {"fov": 60})", "camera.fov: unknown key (did you mean 'fov_y_deg'?)"},
    // materials
    {R"("materials": {"default": {}})", "materials.default: 'default' is the built-in default material"},
    {R"("materials": {"m": 3})", "materials.m: expected an object, got number"},
    {R"("materials": {"m": {"color": [1.5, 0, 0]}})", "materials.m.color: components must be in [0, 1], got [1.5, 0, 0]"},
    {R"("materials": {"m": {"specular_color": [0, -1, 0]}})", "materials.m.specular_color: components must be in [0, 1]"},
    {R"("materials": {"m": {"k_ambient": -0.1}})", "materials.m.k_ambient: must be in [0, 1], got -0.1"},
    {R"("materials": {"m": {"k_specular": 1.1}})", "materials.m.k_specular: must be in [0, 1], got 1.1"},
    {R"("materials": {"m": {"shininess": -1}})", "materials.m.shininess: must be >= 0, got -1"},
    {R"("materials": {"m": {"emission": [0, 0, -1]}})", "materials.m.emission: components must be >= 0"},
    {R"("materials": {"m": {"opacity": 1.5}})", "materials.m.opacity: must be in [0, 1], got 1.5"},
    {R"("materials": {"m": {"double_sided": 1}})", "materials.m.double_sided: expected true or false, got number"},
    {R"("materials": {"m": {"model": "pbr"}})", "materials.m.model: unknown model 'pbr' (expected phong or toon)"},
    {R"("materials": {"m": {"toon_bands": 1}})", "materials.m.toon_bands: must be an integer in 2..256, got 1"},
    {R"("materials": {"m": {"toon_bands": 3.5}})", "materials.m.toon_bands: must be an integer in 2..256, got 3.5"},
    {R"("materials": {"m": {"texture": "missing.png"}})", "materials.m.texture: texture file 'missing.png' not found"},
    {R"("materials": {"m": {"shinyness": 3}})", "materials.m.shinyness: unknown key (did you mean 'shininess'?)"},
    {R"("materials": {"my wood": {"k_diffuse": "x"}})", "materials[\"my wood\"].k_diffuse: expected a number, got string"},
    // lights
    {R"("lights": [3])", "lights[0]: expected an object, got number"},
    {R"("lights": [{"position": [0, 0, 0]}])", "lights[0].type: required key is missing"},
    {R"("lights": [{"type": "area"}])", "lights[0].type: unknown light type 'area'"},
    {R"("lights": [{"type": "directional"}])", "lights[0].direction: required key is missing"},
    {R"("lights": [{"type": "spot", "position": [0, 0, 0]}])", "lights[0].direction: required key is missing"},
    {R"("lights": [{"type": "directional", "direction": [0, 0, 0]}])", "lights[0].direction: direction must be nonzero"},
    {R"("lights": [{"type": "directional", "direction": [0, -1, 0], "position": [0, 0, 0]}])", "lights[0].position: does not apply to directional lights"},
    {R"("lights": [{"type": "point", "position": [0, 0, 0], "cutoff_deg": 10}])", "lights[0].cutoff_deg: does not apply to point lights"},
    {R"("lights": [{"type": "point", "position": [0, 0, 0], "intensty": [1, 1, 1]}])", "lights[0].intensty: unknown key (did you mean 'intensity'?)"},
    {R"("lights": [{"type": "point", "position": [0, 0, 0], "intensity": [1, -1, 1]}])", "lights[0].intensity: components must be >= 0"},
    {R"("lights": [{"type": "point", "position": [0, 0, 0], "attenuation": [1, -1, 1]}])", "lights[0].attenuation: coefficients must be >= 0 and not all zero"},
    {R"("lights": [{"type": "point", "position": [0, 0, 0], "range": 0}])", "lights[0].range: must be > 0, got 0"},
    {R"("lights": [{"type": "point", "position": [0, 0, 0], "range": "far"}])", "lights[0].range: expected a number, got string"},
    {R"("lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "cutoff_deg": 0}])", "lights[0].cutoff_deg: must be in (0, 90], got 0"},
    {R"("lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "exponent": -1}])", "lights[0].exponent: must be >= 0, got -1"},
    {R"("lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "inner_deg": 30}])", "lights[0].inner_deg: must be in [0, 30), got 30"},
    {R"("lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "inner_deg": 10, "exponent": 2}])", "lights[0].inner_deg: inner_deg (smooth cone) and exponent (cosine power) are alternatives"},
    {R"("lights": [{"type": "point", "generate": "point", "position": [0, 0, 0]}])", "lights[0]: give either type (one light) or generate (a generator), not both"},
    // generators
    {R"("lights": [{"generate": "point", "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])", "lights[0].count: required key is missing"},
    {R"("lights": [{"generate": "point", "count": 4}])", "lights[0].box: required key is missing"},
    {R"("lights": [{"generate": "area", "count": 4}])", "lights[0].generate: unknown light type 'area'"},
    {R"("lights": [{"generate": "point", "count": 0, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])", "lights[0].count: must be an integer in 1..1048576, got 0"},
    {R"("lights": [{"generate": "point", "count": 2000000, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])", "lights[0].count: must be an integer in 1..1048576, got 2000000"},
    {R"("lights": [{"generate": "point", "count": 1, "seed": -1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])", "lights[0].seed: must be an integer in 0..18446744073709551615, got -1"},
    {R"("lights": [{"generate": "point", "count": 1, "seed": 1.5, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}}])", "lights[0].seed: must be an integer in 0..18446744073709551615, got 1.5"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [2, 0, 0], "max": [1, 1, 1]}}])", "lights[0].box: min [2, 0, 0] must be <= max [1, 1, 1] in every component"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0]}}])", "lights[0].box.max: required key is missing"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1], "mid": 1}}])", "lights[0].box.mid: unknown key"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "intensity": {"min": [1, 1, 1], "max": [0, 0, 0]}}])", "lights[0].intensity: min [1, 1, 1] must be <= max [0, 0, 0]"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "intensity": {"min": [-1, 0, 0], "max": [0, 0, 0]}}])", "lights[0].intensity.min: components must be >= 0"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "position": [0, 0, 0]}])", "lights[0].position: does not apply to light generators"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "attenuation": [0, 0, 0]}])", "lights[0].attenuation: coefficients must be >= 0 and not all zero"},
    {R"("lights": [{"generate": "spot", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "cutoff_deg": 91}])", "lights[0].cutoff_deg: must be in (0, 90], got 91"},
    {R"("lights": [{"generate": "directional", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "range": 3}])", "lights[0].range: does not apply to directional lights"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "range": {"lights_per_point": 0}}])", "lights[0].range.lights_per_point: must be > 0, got 0"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "range": {"per_point": 4}}])", "lights[0].range.per_point: unknown key"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "range": {"floor_y": 0}}])", "lights[0].range.lights_per_point: required key is missing"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [0, 1, 1]}, "range": {"lights_per_point": 4}}])", "lights[0].range: no range gives 4 lights per point of the plane y = 0"},
    {R"("lights": [{"generate": "spot", "count": 9, "box": {"min": [0, 1, 0], "max": [1, 2, 1]}, "direction": [0, 1, 0], "range": {"lights_per_point": 4}}])", "lights[0].range: no range gives 4 lights per point of the plane y = 0"},
    {R"("lights": [{"type": "point", "position": [0, 0, 0], "range": {"lights_per_point": 4}}])", "lights[0].range: expected a number, got object"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "attenuation": {"relative_to_range": [1, 0, 4]}}])", "lights[0].attenuation: relative_to_range needs a range"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "range": 2, "attenuation": {"relative_to_range": [0, 0, 0]}}])", "lights[0].attenuation.relative_to_range: coefficients must be >= 0 and not all zero"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "range": 2, "attenuation": {"scaled": [1, 0, 4]}}])", "lights[0].attenuation.scaled: unknown key"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "intensity": {"hsv": {"min": [0, 0, 0], "max": [400, 1, 1]}}}])", "lights[0].intensity.hsv.max: hue must be in [0, 360] degrees and saturation in [0, 1], got [400, 1, 1]"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "intensity": {"hsv": {"min": [0, 0, 0], "max": [360, 2, 1]}}}])", "lights[0].intensity.hsv.max: hue must be in [0, 360] degrees and saturation in [0, 1]"},
    {R"("lights": [{"generate": "point", "count": 1, "box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "intensity": {"hsv": {"min": [0, 0, 0], "max": [360, 1, 1]}, "min": [0, 0, 0]}}])", "lights[0].intensity.min: unknown key"},
    // objects
    {R"("objects": [{"material": "x"}])", "objects[0].mesh: required key is missing"},
    {R"("objects": [{"mesh": 3}])", "objects[0].mesh: expected a string, got number"},
    {R"("objects": [{"mesh": "Cube"}])", "objects[0].mesh: unknown primitive 'Cube' (did you mean 'cube'?"},
    {R"("objects": [{"mesh": "Sphere"}])", "objects[0].mesh: unknown primitive 'Sphere' (did you mean 'sphere'?"},
    {R"("objects": [{"mesh": "teapot"}])", "objects[0].mesh: unknown primitive 'teapot' (expected plane"},
    {R"("objects": [{"mesh": "model.obj"}])", "objects[0].mesh: unknown primitive 'model.obj'"},
    {R"("objects": [{"mesh": "sphere", "segments": 2}])", "objects[0].segments: must be an integer in 3..1024, got 2"},
    {R"("objects": [{"mesh": "torus", "segments": 1025}])", "objects[0].segments: must be an integer in 3..1024, got 1025"},
    {R"("objects": [{"mesh": "plane", "segments": 0}])", "objects[0].segments: must be an integer in 1..1024, got 0"},
    {R"("objects": [{"mesh": "cube", "segments": 4}])", "objects[0].segments: the cube has no segments"},
    {R"("objects": [{"mesh": "cube", "material": 1}])", "objects[0].material: expected a string, got number"},
    {R"("objects": [{"mesh": "cube", "scale": [1, 0, 1]}])", "objects[0].scale: components must be nonzero, got [1, 0, 1]"},
    {R"("objects": [{"mesh": "cube", "translate": [1, 0, "a"]}])", "objects[0].translate[2]: expected a number, got string"},
    {R"("objects": [{"mesh": "cube", "rotate_deg": [1, 0]}])", "objects[0].rotate_deg: expected an array of 3 numbers, got an array of 2"},
    {R"("objects": [{"mesh": "cube", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "scale": [2, 2, 2]}])", "objects[0].scale: an object takes either matrix or translate/rotate_deg/scale, not both"},
    {R"("objects": [{"mesh": "cube", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0]}])", "objects[0].matrix: expected an array of 16 numbers (column-major), got an array of 12"},
    {R"("objects": [{"mesh": "cube", "matrix": [1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]}])", "objects[0].matrix: matrix is singular"},
    {R"("objects": [{"mesh": "cube", "matrix": [1,0,0,1, 0,1,0,0, 0,0,1,0, 0,0,0,1]}])", "objects[0].matrix: the last row (elements 3, 7, 11, 15) must be 0, 0, 0, 1"},
    {R"("objects": [{"mesh": "duck.glb", "segments": 8}])", "objects[0].segments: only built-in primitives take segments"},
    {R"("objects": [{"mesh": "cube", "translate": [0, 0, 0], "extra": true}])", "objects[0].extra: unknown key (expected one of: mesh, segments, material, translate, rotate_deg, scale, matrix)"},
    // duplicate keys (JSON parsers silently keep the last one)
    {R"("objects": [{"mesh": "cube"}], "objects": 3)", "objects: duplicate key"},
    {R"("lights": [{"type": "point", "position": [0, 0, 0]}, {"type": "point", "position": [0, 0, 0], "position": [1, 0, 0]}])", "lights[1].position: duplicate key"},
    {R"("materials": {"a": {"color": [1, 1, 1]}, "b": {"k_diffuse": 0.1, "k_diffuse": 0.2}})", "materials.b.k_diffuse: duplicate key"},
    {R"("materials": {"a": {}, "a": {}})", "materials.a: duplicate key"},
    {R"("objects": [[{"x": [1, {"y": 1}]}], {"mesh": "cube", "mesh": "cube"}])", "objects[1].mesh: duplicate key"},
    // format
    {R"("format": 1)", "format: duplicate key"},
    // animation (SPEC 13)
    {R"("animation": 1)", "animation: expected an object, got number"},
    {R"("animation": {"light_orbit": {}})", "animation.light_orbit: unknown key (did you mean 'light_orbits'?)"},
    {R"("animation": {"light_orbits": {"radius": 0.5, "perod_s": 4}})", "animation.light_orbits.perod_s: unknown key (did you mean 'period_s'?)"},
    {R"("animation": {"light_orbits": {"radius": -0.5}})", "animation.light_orbits.radius: must be in [0, 1e+09], got -0.5"},
    {R"("animation": {"light_orbits": {"radius": "1"}})", "animation.light_orbits.radius: expected a number, got string"},
    {R"("animation": {"light_orbits": {"period_s": 0}})", "animation.light_orbits.period_s: must be >= 1e-06, got 0"},
    {R"("animation": {"light_orbits": {"period_s": null}})", "animation.light_orbits.period_s: expected a number, got null"},
    {R"("animation": {"light_orbits": {"seed": 1.5}})", "animation.light_orbits.seed: must be an integer in 0..18446744073709551615, got 1.5"},
    {R"("animation": {"light_orbits": {"seed": -1}})", "animation.light_orbits.seed: must be an integer"},
    {R"("animation": {"light_orbits": []})", "animation.light_orbits: expected an object, got array"},
};

TEST(SceneJsonAnimation, LightOrbitsAreReadWithTheViewersDefaults) {
    EXPECT_FALSE(parseOk("").light_orbits) << "no animation: the lights stand still";
    EXPECT_FALSE(parseOk(R"("animation": {})").light_orbits);
    const Scene given = parseOk(R"("animation": {"light_orbits": {"radius": 0.25, "period_s": 4, "seed": 7}})");
    ASSERT_TRUE(given.light_orbits);
    EXPECT_EQ(given.light_orbits->radius, 0.25);
    EXPECT_EQ(given.light_orbits->period_s, 4.0);
    EXPECT_EQ(given.light_orbits->seed, 7u);
    const Scene defaults = parseOk(R"("animation": {"light_orbits": {}})");
    ASSERT_TRUE(defaults.light_orbits);
    EXPECT_EQ(defaults.light_orbits->radius, LightOrbits{}.radius);
    EXPECT_EQ(defaults.light_orbits->period_s, LightOrbits{}.period_s);
    EXPECT_EQ(defaults.light_orbits->seed, LightOrbits{}.seed);
}

TEST(SceneJsonRejectsSetup, FormatVersionIsChecked) {
    auto scene = parseSceneJson(R"({"format": "gbr-scene/2"})", "scene.json", {}, {});
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().message, "scene.json: format: unsupported format 'gbr-scene/2' (expected gbr-scene/1)");
    EXPECT_EQ(parseSceneJson(R"({"format": 1})", "scene.json", {}, {}).error().message,
              "scene.json: format: expected a string, got number");
    EXPECT_EQ(parseSceneJson("[1, 2]", "scene.json", {}, {}).error().message,
              "scene.json: expected a JSON object at the top level, got array");
}

INSTANTIATE_TEST_SUITE_P(Rules, SceneJsonRejects, testing::ValuesIn(kRejections));

// ---------------------------------------------------------------------------------------------
// Files: loadScene, relative textures, caps

TEST(SceneFiles, LoadSceneResolvesTexturesRelativeToTheSceneFile) {
    TempDir dir;
    dir.write("textures/checker.png", png2x2());
    const fs::path file = dir.write("scenes/s.json", R"({"format": "gbr-scene/1",
        "materials": {"a": {"texture": "../textures/checker.png"}, "b": {"texture": "../textures/checker.png"}},
        "objects": [{"mesh": "plane", "material": "a"}]})");
    auto scene = loadScene(file, {});
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->source, file.string());
    ASSERT_EQ(scene->textures.size(), 1u) << "one file, one texture";
    const Texture& texture = scene->textures[0];
    EXPECT_EQ(texture.width, 2);
    EXPECT_EQ(texture.height, 2);
    EXPECT_TRUE(texture.srgb);
    ASSERT_EQ(texture.rgba8.size(), 16u);
    EXPECT_EQ(std::vector<int>(texture.rgba8.begin(), texture.rgba8.begin() + 4), (std::vector<int>{255, 0, 0, 255}));
    EXPECT_EQ(std::vector<int>(texture.rgba8.end() - 4, texture.rgba8.end()), (std::vector<int>{255, 255, 255, 128}));
    EXPECT_EQ(scene->materials.at(1).base_texture.texture, 0);
    EXPECT_EQ(scene->materials.at(2).base_texture.texture, 0);
}

TEST(SceneFiles, UndecodableAndOversizedTexturesAreRefused) {
    TempDir dir;
    dir.write("bad.png", "this is not a png");
    // A valid PNG header claiming 20000 x 2 pixels, with no image data after it.
    std::string huge = png2x2().substr(0, 33);
    huge[16] = 0x00, huge[17] = 0x00, huge[18] = 0x4e, huge[19] = 0x20;  // width 20000
    dir.write("huge.png", huge);
    const fs::path bad = dir.write("bad.json", R"({"format": "gbr-scene/1", "materials": {"m": {"texture": "bad.png"}}})");
    const fs::path big = dir.write("big.json", R"({"format": "gbr-scene/1", "materials": {"m": {"texture": "huge.png"}}})");
    auto a = loadScene(bad, {});
    ASSERT_FALSE(a);
    EXPECT_EQ(a.error().code, ExitCode::BadInput);
    EXPECT_NE(a.error().message.find("materials.m.texture: "), std::string::npos) << a.error().message;
    EXPECT_NE(a.error().message.find("cannot decode image"), std::string::npos) << a.error().message;
    auto b = loadScene(big, {});
    ASSERT_FALSE(b);
    EXPECT_NE(b.error().message.find("image is 20000x2, sides must be 1..16384"), std::string::npos)
        << b.error().message;
}

TEST(SceneFiles, MissingAndUnknownFilesAreBadInput) {
    auto missing = loadScene("no/such/scene.json", {});
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, ExitCode::BadInput);
    EXPECT_EQ(missing.error().message, "no/such/scene.json: scene file not found");
    auto missing_gltf = loadScene("no/such/model.glb", {});
    ASSERT_FALSE(missing_gltf);
    EXPECT_EQ(missing_gltf.error().message, "no/such/model.glb: glTF file not found");
    auto unknown = loadScene("scene.obj", {});
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error().code, ExitCode::BadInput);
    EXPECT_EQ(unknown.error().message, "scene.obj: unknown scene file type '.obj' (expected .json, .gltf or .glb)");
}

TEST(SceneFiles, DirectoryIsRefused) {
    TempDir dir;
    fs::create_directories(dir.path() / "folder.json");
    auto scene = loadScene(dir.path() / "folder.json", {});
    ASSERT_FALSE(scene);
    EXPECT_NE(scene.error().message.find("is a directory"), std::string::npos);
}

TEST(SceneFiles, GltfObjectGetsObjectIndexAndMaterialOverride) {
    const fs::path box = fs::path(GBR_GLTF_SAMPLES) / "Box" / "Box.glb";
    if (!fs::exists(box)) GTEST_SKIP() << "glTF samples not available";
    const std::string text = R"({"format": "gbr-scene/1", "materials": {"red": {"color": [1, 0, 0]}},
        "objects": [{"mesh": "cube"}, {"mesh": ")" + box.string() + R"(", "material": "red", "translate": [5, 0, 0]}]})";
    auto scene = parseSceneJson(text, "scene.json", {}, {});
    ASSERT_TRUE(scene) << scene.error().message;
    ASSERT_GE(scene->instances.size(), 2u);
    for (std::size_t i = 1; i < scene->instances.size(); ++i) {
        EXPECT_EQ(scene->instances[i].object, 1);
        EXPECT_EQ(scene->instances[i].material(scene->meshes), 1);
        EXPECT_NEAR(scene->instances[i].transform[3][0], 5.0, 1e-9) << "placed by the object's transform";
    }
}

TEST(SceneFiles, GltfFileLoadsAsAWholeScene) {
    const fs::path box = fs::path(GBR_GLTF_SAMPLES) / "Box" / "Box.glb";
    if (!fs::exists(box)) GTEST_SKIP() << "glTF samples not available";
    auto scene = loadScene(box, {});
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->source, box.string());
    ASSERT_FALSE(scene->materials.empty());
    EXPECT_EQ(scene->materials[0].name, "default");
    EXPECT_FALSE(scene->instances.empty());
    EXPECT_FALSE(scene->lights.empty()) << "a glTF without lights gets a default light";
}

}  // namespace
}  // namespace gbr
