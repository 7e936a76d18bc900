// The reference renderer on the project's own scene files and a large mesh: no analytic
// values here, only what must hold for any scene (finite output, alpha in [0, 1], ids and
// terms consistent with the colour), plus timings printed for the record.
#include "reference/reference_renderer.h"
#include "scene/primitives.h"
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace gbr;

namespace {

void checkInvariants(const ChannelImage& image, const Scene& scene) {
    ASSERT_GE(image.channels.size(), 18u);
    const std::size_t n = std::size_t(image.width) * image.height;
    const auto& a = image.channels[3].values;
    const auto& object = image.channels[16].values;
    bool any_transparent = false;
    for (const Material& m : scene.materials) any_transparent |= m.transparent();
    for (const ImageChannel& c : image.channels)
        for (float v : c.values) ASSERT_TRUE(std::isfinite(v)) << c.name;
    for (std::size_t k = 0; k < n; ++k) {
        ASSERT_GE(a[k], 0.0f);
        ASSERT_LE(a[k], 1.0f);
        // An opaque surface covers fully and carries an id.
        if (object[k] < 0.0f) continue;
        ASSERT_EQ(a[k], 1.0f);
        // Without transparency the four terms add up to the colour (float rounding only);
        // outlined pixels take the outline colour and keep their terms.
        if (any_transparent || scene.image.outline) continue;
        for (int c = 0; c < 3; ++c) {
            const float sum = image.channels[4 + c].values[k] + image.channels[7 + c].values[k] +
                              image.channels[10 + c].values[k] + image.channels[13 + c].values[k];
            ASSERT_NEAR(sum, image.channels[c].values[k], 1e-5f * std::max(1.0f, sum));
        }
    }
}

double seconds(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST(ReferenceScenes, ProjectScenesRenderFinite) {
    const std::filesystem::path dir = std::filesystem::path(GBR_SOURCE_DIR) / "scenes";
    int rendered = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        auto scene = loadScene(entry.path(), LoadOptions{});
        ASSERT_TRUE(scene) << entry.path() << ": " << scene.error().message;
        scene->image.width = 160;
        scene->image.height = 90;
        const auto start = std::chrono::steady_clock::now();
        auto image = renderReference(*scene, ReferenceOptions{.progress = false});
        ASSERT_TRUE(image) << entry.path() << ": " << image.error().message;
        std::printf("%s: %zu lights, 160x90 in %.3f s\n", entry.path().filename().c_str(),
                    scene->lights.size(), seconds(start));
        SCOPED_TRACE(entry.path().string());
        checkInvariants(*image, *scene);
        ++rendered;
    }
    EXPECT_GT(rendered, 0) << "no scene file in " << dir;
}

TEST(ReferenceScenes, LargeMeshBuildAndRender) {
    Scene s;
    s.image.width = 320;
    s.image.height = 180;
    s.camera.position = {0.0, 0.0, 2.0};
    s.camera.forward = {0.0, 0.0, -1.0};
    s.materials.push_back(Material{});
    // A sphere fine enough for ~100k triangles.
    s.meshes.push_back(makePrimitive(PrimitiveKind::Sphere, 320));
    s.instances.push_back(Instance{});
    Light l;
    l.type = LightType::Point;
    l.position = {1.0, 1.0, 2.0};
    s.lights.push_back(l);
    auto renderer = ReferenceRenderer::make(s, ReferenceOptions{.progress = false});
    ASSERT_TRUE(renderer) << renderer.error().message;
    const auto start = std::chrono::steady_clock::now();
    auto rendered = renderer->render();
    ASSERT_TRUE(rendered) << rendered.error().message;
    const ChannelImage& image = *rendered;
    std::printf("sphere: %zu triangles, BVH %.1f ms, 320x180 render %.3f s\n",
                renderer->bvhTriangles(), renderer->bvhBuildSeconds() * 1e3, seconds(start));
    EXPECT_GT(renderer->bvhTriangles(), 90000u);
    checkInvariants(image, s);
    // The sphere (radius 0.5 at distance 2) covers the centre and not the corners.
    EXPECT_EQ(image.channels[3].values[90 * 320 + 160], 1.0f);
    EXPECT_EQ(image.channels[3].values[0], 0.0f);
}
