// Every scene shipped in scenes/ must load: a broken example is a bug users meet first.
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace gbr {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(GBR_SOURCE_DIR) / "scenes";

std::vector<fs::path> sceneFiles() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(kScenes))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

Scene load(const std::string& name) {
    auto scene = loadScene(kScenes / name, {});
    EXPECT_TRUE(scene.has_value()) << (scene ? "" : scene.error().message);
    return scene ? std::move(*scene) : Scene{};
}

TEST(ScenesDir, EveryJsonSceneParses) {
    const auto files = sceneFiles();
    ASSERT_GE(files.size(), 7u) << "showcase, many-lights and the five example scenes";
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        auto scene = loadScene(file, {});
        ASSERT_TRUE(scene.has_value()) << scene.error().message;
        EXPECT_FALSE(scene->instances.empty());
        EXPECT_TRUE(scene->warnings.empty()) << "shipped scenes obey the energy rule";
    }
}

TEST(ScenesDir, BuiltinShowcaseMatchesTheFile) {
    const Scene builtin = builtinShowcaseScene();
    const Scene file = load("showcase.json");
    EXPECT_EQ(builtin.source, "built-in showcase scene");
    EXPECT_EQ(builtin.instances.size(), file.instances.size());
    EXPECT_EQ(builtin.lights.size(), file.lights.size());
    EXPECT_EQ(builtin.materials.size(), file.materials.size());
}

TEST(ScenesDir, ExampleScenesShowOneLightTypeEach) {
    const auto only = [](const Scene& scene, LightType type) {
        return !scene.lights.empty() && std::all_of(scene.lights.begin(), scene.lights.end(),
                                                    [&](const Light& l) { return l.type == type; });
    };
    EXPECT_TRUE(only(load("directional.json"), LightType::Directional));
    EXPECT_TRUE(only(load("point.json"), LightType::Point));
    EXPECT_TRUE(only(load("spot.json"), LightType::Spot));
    const Scene ambient = load("ambient.json");
    EXPECT_TRUE(ambient.lights.empty());
    EXPECT_GT(ambient.ambient.x, 0.0);
}

TEST(ScenesDir, MaterialGalleryIsARowOfSpheresUnderOneLight) {
    const Scene gallery = load("material-gallery.json");
    EXPECT_EQ(gallery.lights.size(), 1u);
    const auto material = [&](const std::string& name) -> const Material* {
        for (const Material& m : gallery.materials)
            if (m.name == name) return &m;
        ADD_FAILURE() << "no material " << name;
        return nullptr;
    };
    const Material* matte = material("matte");
    const Material* shiny = material("shiny");
    const Material* low_contrast = material("low-contrast");
    ASSERT_TRUE(matte && shiny && low_contrast);
    EXPECT_GT(matte->k_diffuse, 5 * matte->k_specular);
    EXPECT_GT(shiny->k_specular, 2 * shiny->k_diffuse);
    EXPECT_GT(low_contrast->k_ambient, low_contrast->k_diffuse + low_contrast->k_specular);
    for (int n : {2, 8, 32, 128, 256}) {
        const Material* m = material("shininess-" + std::to_string(n));
        ASSERT_NE(m, nullptr);
        EXPECT_EQ(m->shininess, n);
    }
}

TEST(ScenesDir, ManyLightsSceneGeneratesItsLights) {
    EXPECT_EQ(load("many-lights.json").lights.size(), 1024u);
}

}  // namespace
}  // namespace gbr
