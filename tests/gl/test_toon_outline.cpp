// Toon shading (SPEC 4.2): a sphere under one light shows exactly toon_bands diffuse levels,
// each ceil(f N) / N x k_d x C x I; and the outline pass (passes/outline_pass.h) darkens
// silhouettes and nothing on flat or smooth interiors.
#include "support/gl_test_support.h"

#include "passes/outline_pass.h"

#include <glm/gtc/matrix_transform.hpp>

#include <map>
#include <set>

namespace gbr::test {
namespace {

Material toon(glm::dvec3 color, int bands) {
    Material m;
    m.name = "toon";
    m.color = color;
    m.k_ambient = 0.0;
    m.k_diffuse = 0.8;
    m.k_specular = 0.0;
    m.model = ShadingModel::Toon;
    m.toon_bands = bands;
    return m;
}

TEST(Toon, SphereShowsExactlyToonBandsDiffuseLevels) {
    for (int bands : {2, 4, 5}) {
        Scene s = emptyScene(128, 128);
        const glm::dvec3 color(0.9, 0.7, 0.5);
        addInstance(s, addMesh(s, PrimitiveKind::Sphere, 64), glm::dmat4(1.0), addMaterial(s, toon(color, bands)));
        lookAt(s, {0, 0, 2.2}, {0, 0, 0});
        Light light;
        light.type = LightType::Directional;
        // From the upper left and in front, so the terminator crosses the visible disc and
        // every band covers many pixels.
        light.direction = glm::normalize(glm::dvec3(1.0, -0.6, -0.7));
        light.intensity = glm::dvec3(1.0);
        s.lights.push_back(light);
        for (LightingStrategy strategy : {LightingStrategy::DeferredNaive, LightingStrategy::Forward}) {
            const FrameResult frame = renderOrFail(s, {.strategy = strategy});
            std::map<float, int> levels;  // lit red values and their pixel counts
            int unlit = 0;
            for (int j = 0; j < s.image.height; ++j)
                for (int i = 0; i < s.image.width; ++i) {
                    const glm::vec4 p = pixel(frame.radiance, i, j);
                    if (p.a != 1.0f) continue;
                    if (p.r == 0.0f) ++unlit;
                    else ++levels[p.r];
                }
            EXPECT_EQ(int(levels.size()), bands) << strategyName(strategy) << " with " << bands << " bands";
            EXPECT_GT(unlit, 100) << "the terminator must be in view";
            // Each level is k / N x k_d x C_r x I (the band value is exact in float: one
            // division and two products of representable values, < 1e-7 relative).
            std::set<int> seen;
            for (const auto& [value, count] : levels) {
                const double k = value / (0.8 * color.r) * bands;
                EXPECT_NEAR(k, std::round(k), 1e-5) << "level " << value << " is not a band";
                seen.insert(int(std::lround(k)));
                EXPECT_GT(count, 20) << "band " << k << " covers too few pixels to be a band";
            }
            EXPECT_EQ(int(seen.size()), bands);
            if (!seen.empty()) {
                EXPECT_EQ(*seen.begin(), 1);
                EXPECT_EQ(*seen.rbegin(), bands);
            }
        }
    }
}

// A sphere floating in front of a floor that reaches the horizon: silhouettes against the
// background and against the far floor, the floor's flat interior, the sphere's smooth one.
struct OutlineScene {
    Scene scene;
    int sphere_object = 1;
    int floor_object = 0;
};

OutlineScene outlineScene(double width_px) {
    OutlineScene o;
    Scene& s = o.scene;
    s = emptyScene(160, 120);
    s.image.background = glm::dvec3(0.3, 0.4, 0.5);
    s.ambient = glm::dvec3(0.2);
    Material floor = toon({0.6, 0.6, 0.6}, 3);
    floor.k_ambient = 0.2;
    Material ball = toon({0.8, 0.3, 0.2}, 4);
    ball.k_ambient = 0.2;
    addInstance(s, addMesh(s, PrimitiveKind::Plane, 1), glm::scale(glm::dmat4(1.0), glm::dvec3(60, 1, 60)),
                addMaterial(s, floor), o.floor_object);
    addInstance(s, addMesh(s, PrimitiveKind::Sphere, 48), glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1.2, 0)),
                addMaterial(s, ball), o.sphere_object);
    lookAt(s, {0, 1.5, 2.0}, {0, 1.0, 0});
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::normalize(glm::dvec3(-0.4, -1, -0.5));
    light.intensity = glm::dvec3(0.9);
    s.lights.push_back(light);
    s.image.outline = Outline{width_px, glm::dvec3(1.0, 0.0, 1.0)};  // magenta: no lit pixel has it
    return o;
}

void expectOutlineAtSilhouettesOnly(double width_px) {
    const OutlineScene o = outlineScene(width_px);
    Scene plain = o.scene;
    plain.image.outline.reset();
    const FrameResult with = renderOrFail(o.scene, {.write_ids = true});
    const FrameResult without = renderOrFail(plain, {.write_ids = true});
    ASSERT_TRUE(with.plan.runs("outline"));
    ASSERT_FALSE(without.plan.runs("outline"));
    const int w = o.scene.image.width, h = o.scene.image.height, W = outlineWidthPixels(width_px);
    auto id = [&](int i, int j) { return int(without.object_ids[std::size_t(j) * w + i]); };
    auto outlined = [&](int i, int j) { return pixel(with.radiance, i, j) != pixel(without.radiance, i, j); };
    // Non-sphere pixels within `reach` along the axes (what the pass looks at), or in a square.
    auto axisNeighbour = [&](int i, int j, int reach, auto&& pred) {
        for (int k = 1; k <= reach; ++k)
            for (auto [di, dj] : {std::pair{k, 0}, {-k, 0}, {0, k}, {0, -k}}) {
                const int x = i + di, y = j + dj;
                if (x >= 0 && y >= 0 && x < w && y < h && pred(id(x, y))) return true;
            }
        return false;
    };
    auto squareNeighbour = [&](int i, int j, int reach, auto&& pred) {
        for (int dj = -reach; dj <= reach; ++dj)
            for (int di = -reach; di <= reach; ++di) {
                const int x = i + di, y = j + dj;
                if (x >= 0 && y >= 0 && x < w && y < h && pred(id(x, y))) return true;
            }
        return false;
    };
    int silhouette = 0, floor_interior = 0, sphere_interior = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const std::string where = "pixel " + std::to_string(i) + "," + std::to_string(j);
            if (outlined(i, j)) {
                ASSERT_EQ(pixel(with.radiance, i, j), glm::vec4(1.0f, 0.0f, 1.0f, 1.0f)) << where;
            }
            if (id(i, j) < 0) {
                ASSERT_FALSE(outlined(i, j)) << where << ": the background is never outlined";
            } else if (id(i, j) == o.floor_object) {
                // Flat: outlined only where the background is within the width (the horizon).
                const bool near_sky = axisNeighbour(i, j, W, [](int v) { return v < 0; });
                if (!near_sky) {
                    ASSERT_FALSE(outlined(i, j)) << where << ": flat floor interior outlined";
                    ++floor_interior;
                }
            } else {
                // The sphere: outlined within W of anything else (background, or the floor far
                // behind), never where nothing else is near (its smooth interior).
                if (axisNeighbour(i, j, W, [&](int v) { return v != o.sphere_object; })) {
                    ASSERT_TRUE(outlined(i, j)) << where << ": silhouette pixel not outlined";
                    ++silhouette;
                } else if (!squareNeighbour(i, j, W + 3, [&](int v) { return v != o.sphere_object; })) {
                    ASSERT_FALSE(outlined(i, j)) << where << ": smooth sphere interior outlined";
                    ++sphere_interior;
                }
            }
        }
    EXPECT_GT(silhouette, 40 * W);
    EXPECT_GT(floor_interior, 1000);
    EXPECT_GT(sphere_interior, 300);
}

TEST(ToonOutline, OnePixelOutlineAtSilhouettesNotOnInteriors) { expectOutlineAtSilhouettesOnly(1.0); }
TEST(ToonOutline, ThreePixelOutlineIsThreePixelsWide) { expectOutlineAtSilhouettesOnly(3.0); }

TEST(ToonOutline, CubeCreasesAreOutlined) {
    Scene s = emptyScene(96, 96);
    Material grey = toon({0.8, 0.8, 0.8}, 3);
    grey.k_ambient = 0.2;  // ambient only: every face the same non-black colour
    addInstance(s, addMesh(s, PrimitiveKind::Cube), glm::rotate(glm::rotate(glm::dmat4(1.0), 0.6, glm::dvec3(0, 1, 0)), 0.4, glm::dvec3(1, 0, 0)),
                addMaterial(s, grey));
    lookAt(s, {0, 0, 3}, {0, 0, 0});
    s.ambient = glm::dvec3(0.5);
    s.image.outline = Outline{1.0, glm::dvec3(0.0)};
    Scene plain = s;
    plain.image.outline.reset();
    const FrameResult with = renderOrFail(s);
    const FrameResult without = renderOrFail(plain);
    // Inside the cube's silhouette (2+ pixels from the background) some pixels are outlined:
    // the edges between its faces, where the normal turns by 90 degrees.
    int inner_outlined = 0;
    for (int j = 3; j < 93; ++j)
        for (int i = 3; i < 93; ++i) {
            bool interior = true;
            for (int d = -3; d <= 3; ++d)
                interior = interior && pixel(without.radiance, i + d, j).a == 1.0f &&
                           pixel(without.radiance, i, j + d).a == 1.0f;
            if (interior && pixel(with.radiance, i, j) != pixel(without.radiance, i, j)) ++inner_outlined;
        }
    EXPECT_GT(inner_outlined, 40);
}

TEST(ToonOutline, ForwardStrategySkipsTheOutlineAndSaysWhy) {
    const OutlineScene o = outlineScene(1.0);
    const FrameResult frame = renderOrFail(o.scene, {.strategy = LightingStrategy::Forward});
    EXPECT_FALSE(frame.plan.runs("outline"));
    bool reasoned = false;
    for (const PlannedPass& p : frame.plan.passes)
        if (p.name == "outline") reasoned = p.reason.find("G-buffer") != std::string::npos;
    EXPECT_TRUE(reasoned) << frame.plan.explain();
    ASSERT_FALSE(frame.plan.warnings.empty());
}

}  // namespace
}  // namespace gbr::test
