// The light kinds as data (util/light_kinds.h): every place that used to write the three kinds
// out by hand now follows from kLightKinds. Each test walks the table, so a new row is
// checked without editing the test.
#include "frame/shader_variant.h"
#include "lighting/light_list.h"
#include "reference/shading.h"
#include "scene/scene_loader.h"
#include "util/light_kinds.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace gbr {
namespace {

Light lightOf(LightType type, double x) {
    Light light;
    light.type = type;
    light.position = glm::dvec3(x, 1.0, -5.0);
    light.direction = glm::dvec3(0.0, -1.0, 0.0);
    light.range = 50.0;
    return light;
}

TEST(LightKinds, NamesAreUniqueAndReadBack) {
    std::set<std::string> names, glsl_names;
    for (const LightKind& kind : kLightKinds) {
        EXPECT_TRUE(names.insert(kind.name).second) << kind.name;
        EXPECT_TRUE(glsl_names.insert(kind.glsl_name).second) << kind.glsl_name;
        ASSERT_NE(lightKindNamed(kind.name), nullptr) << kind.name;
        EXPECT_EQ(lightKindNamed(kind.name)->type, kind.type);
        EXPECT_NE(lightKindNameList().find(kind.name), std::string::npos);
    }
    EXPECT_EQ(lightKindNamed("no such kind"), nullptr);
    // "a, b or c": the last two joined by "or", for messages.
    const std::string list = lightKindNameList();
    EXPECT_EQ(list.substr(list.size() - std::string(kLightKinds.back().name).size()), kLightKinds.back().name);
    if (kLightKindCount > 1) {
        EXPECT_NE(list.find(" or "), std::string::npos) << list;
    }
}

// A kind without a shader variant flag of its name would be compiled out everywhere.
TEST(LightKinds, EveryKindHasItsShaderFlag) {
    for (const LightKind& kind : kLightKinds) {
        bool ShaderFeatures::*flag = nullptr;
        EXPECT_NO_THROW(flag = lightKindFlag(kind.type)) << kind.name;
        if (!flag) continue;
        ShaderFeatures features;
        features.*flag = true;
        EXPECT_NE(features.describe().find(kind.name), std::string::npos) << features.describe();
    }
}

TEST(LightKinds, TheGlslSeesEveryKindAtItsIndexAndTheRecordStride) {
    const std::string glsl = lightKindsGlsl();
    for (std::size_t i = 0; i < kLightKindCount; ++i)
        EXPECT_NE(glsl.find("const uint GBR_LIGHT_" + std::string(kLightKinds[i].glsl_name) + " = " +
                            std::to_string(i) + "u;"),
                  std::string::npos)
            << glsl;
    EXPECT_NE(glsl.find("const int GBR_LIGHT_TEXELS = " + std::to_string(kGpuLightTexels) + ";"), std::string::npos);
    EXPECT_EQ(sizeof(GpuLight), std::size_t(kGpuLightTexels) * 16);
}

// The light list holds one run per kind in the table's order, whatever order the scene gives,
// and the reference's runs are the same.
TEST(LightKinds, TheLightListAndTheReferenceHoldOneRunPerKind) {
    std::vector<Light> lights;
    const LightType order[] = {LightType::Spot, LightType::Point, LightType::Directional, LightType::Point,
                               LightType::Spot, LightType::Spot};
    for (std::size_t i = 0; i < std::size(order); ++i) lights.push_back(lightOf(order[i], double(i)));
    const LightList list = buildLightList(lights, glm::dmat4(1.0), ViewFrustum{}, 0.0);
    Scene scene;
    scene.lights = lights;
    const reference::ShadingScene shading = reference::prepareShadingScene(scene, 0.0);
    std::uint32_t begin = 0;
    for (const LightKind& kind : kLightKinds) {
        const auto expected = std::uint32_t(std::count_if(
            lights.begin(), lights.end(), [&](const Light& l) { return l.type == kind.type; }));
        EXPECT_EQ(list.begin(kind.type), begin) << kind.name;
        EXPECT_EQ(list.count(kind.type), expected) << kind.name;
        EXPECT_EQ(shading.begin(kind.type), list.begin(kind.type)) << kind.name;
        EXPECT_EQ(shading.end(kind.type), list.end(kind.type)) << kind.name;
        for (std::uint32_t i = list.begin(kind.type); i < list.end(kind.type); ++i) {
            EXPECT_EQ(shading.kindAt(i), kind.type) << i;
            EXPECT_EQ(list.kindAt(i), kind.type) << i;
            EXPECT_EQ(list.bounds[i].type, kind.type) << i;
            EXPECT_EQ(list.lights[i].extras.x, kNoShadowMap);
        }
        begin = list.end(kind.type);
    }
    EXPECT_EQ(begin, lights.size());
    EXPECT_EQ(list.unboundedEnd(), list.count(LightType::Directional));
}

// The scene file accepts exactly the keys a kind's row says it has, and names the kind when
// another kind's key appears.
TEST(LightKinds, TheSceneFileTakesTheKeysOfEachKind) {
    struct Key {
        const char* name;
        const char* value;
        bool LightKind::*has;
    };
    const Key keys[] = {{"direction", "[0, -1, 0]", &LightKind::aimed},
                        {"attenuation", "[1, 0, 1]", &LightKind::attenuated},
                        {"range", "5", &LightKind::attenuated},
                        {"cutoff_deg", "20", &LightKind::coned},
                        {"exponent", "2", &LightKind::coned}};
    for (const LightKind& kind : kLightKinds) {
        const std::string base = std::string(R"({"format": "gbr-scene/1", "lights": [{"type": ")") + kind.name + "\"" +
                                 (kind.positioned ? R"(, "position": [0, 2, 0])" : "") +
                                 (kind.aimed ? R"(, "direction": [0, -1, 0])" : "");
        for (const Key& key : keys) {
            if (std::string(key.name) == "direction") continue;  // required by aimed kinds, tested below
            const std::string text = base + ", \"" + key.name + "\": " + key.value + "}]}";
            auto scene = parseSceneJson(text, "kinds.json", {}, {});
            if (kind.*key.has) {
                EXPECT_TRUE(scene.has_value()) << kind.name << " " << key.name << ": " << scene.error().message;
            } else {
                ASSERT_FALSE(scene.has_value()) << kind.name << " " << key.name;
                EXPECT_NE(scene.error().message.find(std::string("does not apply to ") + kind.name + " lights"),
                          std::string::npos)
                    << scene.error().message;
            }
        }
        auto without_direction = parseSceneJson(std::string(R"({"format": "gbr-scene/1", "lights": [{"type": ")") +
                                                    kind.name + "\"" +
                                                    (kind.positioned ? R"(, "position": [0, 2, 0])" : "") + "}]}",
                                                "kinds.json", {}, {});
        EXPECT_EQ(without_direction.has_value(), !kind.aimed) << kind.name;
        if (without_direction) {
            const Light& light = without_direction->lights.at(0);
            EXPECT_EQ(light.attenuation, glm::dvec3(kind.default_attenuation[0], kind.default_attenuation[1],
                                                    kind.default_attenuation[2]))
                << kind.name;
        }
    }
}

}  // namespace
}  // namespace gbr
