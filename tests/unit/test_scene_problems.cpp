// A scene file with several mistakes reports them all in one run (up to a limit), the energy
// rule names its terms and which were defaults, and a scene without any light is warned about.
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gbr {
namespace {

Result<Scene> parse(const std::string& body, LoadOptions options = {}) {
    const std::string text = R"({"format": "gbr-scene/1")" + (body.empty() ? "" : ", " + body) + "}";
    return parseSceneJson(text, "scene.json", {}, options);
}

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

TEST(SceneProblems, OneMistakePerSectionAndElementAllReportedInFileOrder) {
    const auto scene = parse(R"(
        "image": {"width": -5},
        "camera": {"fov_y_deg": 200},
        "ambient": [-1, 0, 0],
        "materials": {"a": {"k_diffuse": 2}, "b": {"colour": [1, 1, 1]}},
        "lights": [{"type": "point", "position": [0, 1, 0], "attenuation": [0, 0, 0]},
                   {"type": "laser"},
                   {"type": "directional", "direction": [0, -1, 0]}],
        "objects": [{"mesh": "cube", "material": "a"}, {"mesh": "teapot"}, {"mesh": "sphere", "scale": [0, 1, 1]}],
        "extra": 1)");
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().code, ExitCode::BadInput);
    const std::vector<std::string> lines = linesOf(scene.error().message);
    // The stray top-level key first, then the sections in the order they are read.
    const std::vector<std::string> expected_starts = {
        "scene.json: extra: unknown key",
        "scene.json: image.width: ",
        "scene.json: camera.fov_y_deg: ",
        "scene.json: ambient: ",
        "scene.json: materials.a.k_diffuse: ",
        "scene.json: materials.b.colour: unknown key",
        "scene.json: lights[0].attenuation: ",
        "scene.json: lights[1].type: unknown light type 'laser'",
        "scene.json: objects[1].mesh: unknown primitive 'teapot'",
        "scene.json: objects[2].scale: "};
    ASSERT_EQ(lines.size(), expected_starts.size()) << scene.error().message;
    for (std::size_t i = 0; i < lines.size(); ++i)
        EXPECT_EQ(lines[i].rfind(expected_starts[i], 0), 0u) << "line " << i << ": " << lines[i];
    // objects[0] names the failed material "a": no second, cascaded "unknown material" line.
    EXPECT_EQ(scene.error().message.find("unknown material"), std::string::npos);
}

TEST(SceneProblems, BeyondTwentyOnlyACountIsKept) {
    std::string lights;
    for (int i = 0; i < 25; ++i) lights += std::string(i ? ", " : "") + R"({"type": "spot"})";
    const auto scene = parse(R"("lights": [)" + lights + "]");
    ASSERT_FALSE(scene);
    const std::vector<std::string> lines = linesOf(scene.error().message);
    ASSERT_EQ(lines.size(), 21u);
    EXPECT_EQ(lines[0].rfind("scene.json: lights[0].position: required key is missing", 0), 0u) << lines[0];
    EXPECT_EQ(lines[19].rfind("scene.json: lights[19].", 0), 0u) << lines[19];
    EXPECT_EQ(lines[20], "scene.json: and 5 more problems");
}

TEST(SceneProblems, AWrongFormatStopsTheReading) {
    const auto scene = parseSceneJson(R"({"format": "gbr-scene/2", "image": {"width": -5}})", "scene.json", {}, {});
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().message,
              "scene.json: format: unsupported format 'gbr-scene/2' (expected gbr-scene/1)");
}

TEST(SceneProblems, EnergyRuleNamesEachTermAndTheDefaults) {
    auto scene = parse(R"("materials": {"shiny": {"k_specular": 0.4}})");
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().message.rfind(
                  "scene.json: materials.shiny: k_ambient 0.1 (default) + k_diffuse 0.6 (default) + "
                  "k_specular 0.4 = 1.1 > 1",
                  0),
              0u)
        << scene.error().message;
    scene = parse(R"("materials": {"hot": {"k_ambient": 0.2, "k_diffuse": 0.5, "k_specular": 0.5}})");
    ASSERT_FALSE(scene);
    EXPECT_NE(scene.error().message.find("k_ambient 0.2 + k_diffuse 0.5 + k_specular 0.5 = 1.2 > 1"),
              std::string::npos)
        << scene.error().message;
    EXPECT_EQ(scene.error().message.find("(default)"), std::string::npos);
}

TEST(SceneProblems, NoLightsAndNoAmbientIsWarnedOnce) {
    auto dark = parse(R"("objects": [{"mesh": "cube"}])");
    ASSERT_TRUE(dark) << dark.error().message;
    ASSERT_EQ(dark->warnings.size(), 1u);
    EXPECT_EQ(dark->warnings[0].rfind("scene.json: the scene has no lights and no ambient", 0), 0u);
    // Either one is enough light to see by: no warning.
    auto ambient = parse(R"("ambient": [0.1, 0.1, 0.1], "objects": [{"mesh": "cube"}])");
    ASSERT_TRUE(ambient);
    EXPECT_TRUE(ambient->warnings.empty());
    auto lit = parse(R"("lights": [{"type": "directional", "direction": [0, -1, 0]}])");
    ASSERT_TRUE(lit);
    EXPECT_TRUE(lit->warnings.empty());
}

}  // namespace
}  // namespace gbr
