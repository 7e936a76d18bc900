// The light key `shadow` of SPEC 4.5 and --shadows (scene/shadow_mode.h): defaults, every
// validation rule with its JSON path, generators, and the GL-only warning's wording.
#include "scene/scene_loader.h"
#include "scene/shadow_mode.h"

#include <gtest/gtest.h>

#include <string>

namespace gbr {
namespace {

Result<Scene> parseLights(const std::string& lights) {
    return parseSceneJson(R"({"format": "gbr-scene/1", "lights": [)" + lights + "]}", "scene.json", {}, {});
}

Scene parseOk(const std::string& lights) {
    auto scene = parseLights(lights);
    EXPECT_TRUE(scene.has_value()) << (scene ? "" : scene.error().message);
    return scene ? std::move(*scene) : Scene{};
}

std::string errorOf(const std::string& lights) {
    auto scene = parseLights(lights);
    if (scene) return "(no error)";
    EXPECT_EQ(scene.error().code, ExitCode::BadInput);
    return scene.error().message;
}

const std::string kSpot = R"("type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0])";

TEST(SceneShadowKey, DefaultsToNoShadowAndTrueTakesSpecDefaults) {
    const Scene none = parseOk("{" + kSpot + "}");
    EXPECT_FALSE(none.lights[0].shadow.casts) << "SPEC 2: shadow false by default";
    const Scene on = parseOk(R"({"type": "point", "position": [0, 1, 0], "shadow": true},
                                {"type": "directional", "direction": [0, -1, 0], "shadow": false})");
    EXPECT_TRUE(on.lights[0].shadow.casts);
    EXPECT_EQ(on.lights[0].shadow.map_size, 2048);
    EXPECT_EQ(on.lights[0].shadow.filter, ShadowFilter::Hard);
    EXPECT_EQ(on.lights[0].shadow.pcf_taps, 3);
    EXPECT_FALSE(on.lights[1].shadow.casts);
}

TEST(SceneShadowKey, ObjectCastsWithItsSettings) {
    const Scene s = parseOk("{" + kSpot + R"(, "shadow": {"map_size": 512, "filter": "pcf", "pcf_taps": 5}},
                             {"type": "directional", "direction": [0, -1, 0], "shadow": {}})");
    EXPECT_TRUE(s.lights[0].shadow.casts);
    EXPECT_EQ(s.lights[0].shadow.map_size, 512);
    EXPECT_EQ(s.lights[0].shadow.filter, ShadowFilter::Pcf);
    EXPECT_EQ(s.lights[0].shadow.pcf_taps, 5);
    EXPECT_TRUE(s.lights[1].shadow.casts) << "an empty object casts with the defaults";
    EXPECT_EQ(s.lights[1].shadow.map_size, 2048);
}

TEST(SceneShadowKey, RefusesBadValuesWithTheirPath) {
    auto expectError = [&](const std::string& shadow, const std::string& path, const std::string& problem) {
        const std::string message = errorOf("{" + kSpot + R"(, "shadow": )" + shadow + "}");
        EXPECT_NE(message.find("scene.json: " + path), std::string::npos) << message;
        EXPECT_NE(message.find(problem), std::string::npos) << message;
    };
    expectError("1", "lights[0].shadow", "expected true, false or an object");
    expectError(R"("yes")", "lights[0].shadow", "expected true, false or an object");
    expectError(R"({"map_sise": 512})", "lights[0].shadow.map_sise", "map_size");
    expectError(R"({"map_size": 1000})", "lights[0].shadow.map_size", "power of two");
    expectError(R"({"map_size": 32})", "lights[0].shadow.map_size", "64..8192");
    expectError(R"({"map_size": 16384})", "lights[0].shadow.map_size", "64..8192");
    expectError(R"({"map_size": 512.5})", "lights[0].shadow.map_size", "integer");
    expectError(R"({"filter": "soft"})", "lights[0].shadow.filter", "hard or pcf");
    expectError(R"({"filter": 1})", "lights[0].shadow.filter", "string");
    expectError(R"({"pcf_taps": 4})", "lights[0].shadow.pcf_taps", "odd");
    expectError(R"({"pcf_taps": 11})", "lights[0].shadow.pcf_taps", "1..9");
    expectError(R"({"pcf_taps": 0})", "lights[0].shadow.pcf_taps", "1..9");
}

TEST(SceneShadowKey, GeneratorsPassItToEveryLight) {
    const Scene s = parseOk(R"({"generate": "spot", "count": 3, "box": {"min": [0, 1, 0], "max": [1, 2, 1]},
                                "direction": [0, -1, 0], "shadow": {"map_size": 256}})");
    ASSERT_EQ(s.lights.size(), 3u);
    for (const Light& l : s.lights) {
        EXPECT_TRUE(l.shadow.casts);
        EXPECT_EQ(l.shadow.map_size, 256);
    }
    EXPECT_TRUE(s.generators[0].prototype.shadow.casts);
}

TEST(SceneShadowKey, ShadowModeOverridesLightsAndGenerators) {
    Scene s = parseOk("{" + kSpot + R"(, "shadow": {"map_size": 512}},
                      {"type": "point", "position": [0, 1, 0]},
                      {"generate": "point", "count": 2, "box": {"min": [0, 1, 0], "max": [1, 2, 1]}})");
    Scene scene_mode = s;
    applyShadowMode(scene_mode, ShadowMode::Scene);
    EXPECT_EQ(shadowCastingLights(scene_mode), (std::vector<std::size_t>{0}));
    Scene on = s;
    applyShadowMode(on, ShadowMode::On);
    EXPECT_EQ(shadowCastingLights(on).size(), 4u);
    EXPECT_EQ(on.lights[0].shadow.map_size, 512) << "on keeps a light's own settings";
    EXPECT_TRUE(on.generators[0].prototype.shadow.casts) << "lights a benchmark regenerates follow";
    Scene off = s;
    applyShadowMode(off, ShadowMode::Off);
    EXPECT_TRUE(shadowCastingLights(off).empty());
    EXPECT_EQ(shadowModeFromName("on"), ShadowMode::On);
    EXPECT_FALSE(shadowModeFromName("yes").has_value());
}

TEST(SceneShadowKey, NamedLightsNameTheFirstEight) {
    EXPECT_EQ(namedLights({}), "");
    EXPECT_EQ(namedLights({3}), "light 3");
    EXPECT_EQ(namedLights({0, 2, 5}), "lights 0, 2 and 5");
    EXPECT_EQ(namedLights({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}), "lights 0, 1, 2, 3, 4, 5, 6, 7 and 2 more");
}

}  // namespace
}  // namespace gbr
