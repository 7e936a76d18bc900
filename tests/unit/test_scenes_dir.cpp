// Every scene shipped in scenes/ must load: a broken example is a bug users meet first.
#include "lighting/light_bounds.h"
#include "scene/light_generator.h"
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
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

// The benchmark's analogue of a public clustered renderer's scene (docs/benchmarks.md): about
// 5k triangles, 1024 point lights from one generator (the benchmark rescales it to 4096), and
// ranges solved for 2 lights per point of the floor (1 to 3 lights per covered pixel).
TEST(ScenesDir, PeerAnalogueIsALowPolySceneUnderPointLights) {
    const Scene scene = load("peer-analogue.json");
    std::size_t triangles = 0;
    for (const Instance& instance : scene.instances) triangles += scene.meshes[instance.mesh].triangle_count();
    EXPECT_GE(triangles, 4500u);
    EXPECT_LE(triangles, 6500u);
    EXPECT_EQ(scene.lights.size(), 1024u);
    ASSERT_EQ(scene.generators.size(), 1u);
    EXPECT_TRUE(std::all_of(scene.lights.begin(), scene.lights.end(),
                            [](const Light& l) { return l.type == LightType::Point && l.range.has_value(); }));
}

TEST(ScenesDir, ManyLightsSceneGeneratesItsLights) {
    const Scene scene = load("many-lights.json");
    EXPECT_EQ(scene.lights.size(), 1024u);
    ASSERT_EQ(scene.generators.size(), 2u) << "kept, so that the benchmark can regenerate any count";
    std::size_t triangles = 0;
    for (const Instance& instance : scene.instances) triangles += scene.meshes[instance.mesh].triangle_count();
    EXPECT_GE(triangles, 200000u) << "a few hundred thousand triangles";
    EXPECT_LE(triangles, 600000u);
    // Coloured, not white: saturated hues all round the circle.
    std::size_t saturated = 0;
    double hue_sum_x = 0.0, hue_sum_y = 0.0;
    for (const Light& light : scene.lights) {
        const glm::dvec3 c = light.intensity;
        const double high = std::max({c.r, c.g, c.b}), low = std::min({c.r, c.g, c.b});
        saturated += low <= 0.25 * high;
        hue_sum_x += c.r - 0.5 * (c.g + c.b);
        hue_sum_y += 0.866 * (c.g - c.b);
    }
    EXPECT_EQ(saturated, scene.lights.size());
    EXPECT_LT(std::hypot(hue_sum_x, hue_sum_y) / double(scene.lights.size()), 0.1)
        << "hues spread evenly, so the mean colour is near grey";
}

// SPEC 9: at every benchmark count an average floor point is reached by 16 to 64
// lights. Counted on the generated lights: each light's exact reach (range, cutoff radius at
// the default EPS 1e-3, spot cone) against floor points on a grid over the lights' footprint.
TEST(ScenesDir, ManyLightsKeepsItsDensityAtEveryCount) {
    Scene scene = load("many-lights.json");
    ASSERT_FALSE(scene.generators.empty());
    const glm::dvec3 lo = scene.generators[0].box_min, hi = scene.generators[0].box_max;
    std::vector<glm::dvec3> floor_points;
    constexpr int kGrid = 24;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j)
            floor_points.push_back({lo.x + (hi.x - lo.x) * (i + 0.5) / kGrid, 0.0,
                                    lo.z + (hi.z - lo.z) * (j + 0.5) / kGrid});
    for (std::size_t count : {1024u, 4096u, 16384u, 65536u}) {
        ASSERT_TRUE(rescaleGenerators(scene, count).has_value());
        std::vector<int> reached(floor_points.size(), 0);
        for (const Light& light : scene.lights) {
            const double reach = lightReach(light, 1e-3);
            const double cos_cutoff = std::cos(glm::radians(light.cutoff_deg));
            for (std::size_t k = 0; k < floor_points.size(); ++k) {
                const glm::dvec3 v = floor_points[k] - light.position;
                const double d = glm::length(v);
                if (d > reach) continue;
                if (light.type == LightType::Spot && glm::dot(v, light.direction) < d * cos_cutoff) continue;
                ++reached[k];
            }
        }
        double mean = 0.0;
        for (int n : reached) mean += n;
        mean /= double(reached.size());
        std::vector<int> sorted = reached;
        std::sort(sorted.begin(), sorted.end());
        std::printf("[ density ] %zu lights: %.1f lights per floor point (10%% %d, median %d, 90%% %d)\n",
                    count, mean, sorted[sorted.size() / 10], sorted[sorted.size() / 2],
                    sorted[sorted.size() * 9 / 10]);
        EXPECT_GE(mean, 16.0) << count;
        EXPECT_LE(mean, 64.0) << count;
    }
}

}  // namespace
}  // namespace gbr
