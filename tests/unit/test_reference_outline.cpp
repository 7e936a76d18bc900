// The toon outline in the CPU reference (SPEC 4.2, 8): the rule of util/outline_rule.h on
// plain grids of distances and normals (each clause on its own, which side of an edge it
// marks, the width, the image border, orthographic cameras), then on rendered scenes: a cube
// on a floor is outlined at its silhouette and nowhere on flat interiors, pixel() agrees
// with render(), and supersampling applies the rule on the sample grid with N x the width.
// Exact: the rule is a set of comparisons; the scenes keep every tested pixel far from a
// threshold.
#include "reference/outline.h"
#include "reference/reference_renderer.h"
#include "scene/primitives.h"
#include "util/outline_rule.h"
#include "util/pi.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <functional>
#include <vector>

using namespace gbr;
using gbr::reference::OutlineRule;
using gbr::reference::OutlineSample;

namespace {

// A w x h grid of samples, read by the rule through at(x, y).
struct Grid {
    int w, h;
    std::vector<OutlineSample> samples;
    Grid(int width, int height, std::function<OutlineSample(int, int)> f) : w(width), h(height) {
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) samples.push_back(f(x, y));
    }
    bool outlined(const OutlineRule& rule, int x, int y) const {
        return rule.outlined(x, y, w, h, [this](int i, int j) { return samples[std::size_t(j) * w + i]; });
    }
    int count(const OutlineRule& rule) const {
        int n = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) n += outlined(rule, x, y);
        return n;
    }
};

const glm::dvec3 kUp{0.0, 0.0, 1.0};  // facing the viewer

OutlineRule rule(double width_px, int samples = 1, bool orthographic = false) {
    return OutlineRule::make(Outline{width_px, glm::dvec3(1.0, 0.0, 1.0)}, samples, orthographic);
}

TEST(OutlineRule, ThresholdsComeFromTheSharedHeader) {
    EXPECT_EQ(kOutlineDepthThreshold, 0.05);
    EXPECT_EQ(kOutlineCreaseDegrees, 30.0);
    EXPECT_EQ(kOutlineNearSideFactor, 1.001);
    EXPECT_EQ(kMaxOutlineWidthPx, 32);
    EXPECT_EQ(outlineWidthPixels(0.2), 1);
    EXPECT_EQ(outlineWidthPixels(2.4), 2);
    EXPECT_EQ(outlineWidthPixels(32.4), 32);
    EXPECT_EQ(outlineWidthPixels(40.0), 32);
    EXPECT_EQ(outlineWidthPixels(1e300), 32);
    EXPECT_FALSE(outlineWidthClamped(32.4));
    EXPECT_TRUE(outlineWidthClamped(32.5));
    EXPECT_TRUE(outlineWidthClamped(40.0));
    // Under --samples N the width is N x width_px on the sample grid, capped there.
    EXPECT_EQ(rule(2.0, 3).width(), 6);
    EXPECT_EQ(rule(20.0, 2).width(), 32);
    EXPECT_EQ(rule(100.0).width(), 32);
}

// A plane slanted in depth: 1 / distance is affine in screen space, so no second difference.
TEST(OutlineRule, SlantedPlaneHasNoEdge) {
    const Grid g(16, 12, [](int x, int y) {
        return OutlineSample{1.0 / (0.1 + 0.02 * x + 0.03 * y), kUp};
    });
    EXPECT_EQ(g.count(rule(3.0)), 0);
    // Orthographic: the distance itself is affine.
    const Grid o(16, 12, [](int x, int y) { return OutlineSample{5.0 + 0.3 * x - 0.2 * y, kUp}; });
    EXPECT_EQ(o.count(rule(3.0, 1, true)), 0);
}

TEST(OutlineRule, SilhouetteMarksTheSurfaceWithinTheWidthNeverTheBackground) {
    // Columns 0..7 see a surface, 8.. the background.
    const Grid g(16, 4, [](int x, int) { return x < 8 ? OutlineSample{2.0, kUp} : OutlineSample{}; });
    for (int width : {1, 2, 5}) {
        const OutlineRule r = rule(width);
        for (int x = 0; x < 16; ++x)
            EXPECT_EQ(g.outlined(r, x, 1), x < 8 && x >= 8 - width) << "x " << x << " width " << width;
    }
}

TEST(OutlineRule, DepthStepMarksTheNearSideOnly) {
    // Near surface at distance 2 on the left, far one at 3 (a 50% step) on the right.
    const Grid g(16, 4, [](int x, int) { return OutlineSample{x < 8 ? 2.0 : 3.0, kUp}; });
    const OutlineRule r = rule(2.0);
    for (int x = 0; x < 16; ++x) EXPECT_EQ(g.outlined(r, x, 1), x == 6 || x == 7) << "x " << x;
    // A 4% step stays below the 5% threshold.
    const Grid small(16, 4, [](int x, int) { return OutlineSample{x < 8 ? 2.0 : 2.08, kUp}; });
    EXPECT_EQ(small.count(r), 0);
    // Orthographic: the same on distance itself.
    EXPECT_EQ(g.count(rule(2.0, 1, true)), 2 * 4);
}

TEST(OutlineRule, ImageBorderIsNeverAnEdge) {
    // A one-pixel near strip (distance 2 over 3) is outlined inside the image, but not in the
    // border column: there one of the two samples is outside, so there is no second difference.
    const Grid inside(8, 8, [](int x, int) { return OutlineSample{x == 4 ? 2.0 : 3.0, kUp}; });
    EXPECT_TRUE(inside.outlined(rule(1.0), 4, 4));
    EXPECT_EQ(inside.count(rule(1.0)), 8);
    const Grid border(8, 8, [](int x, int) { return OutlineSample{x == 0 ? 2.0 : 3.0, kUp}; });
    EXPECT_EQ(border.count(rule(1.0)), 0);
}

TEST(OutlineRule, CreaseMarksTheSideThatIsNotBehind) {
    // A 90-degree crease at equal distance: both sides are within 0.1% of each other, both
    // are outlined next to the crease.
    const glm::dvec3 side{1.0, 0.0, 0.0};
    const Grid equal(12, 3, [&](int x, int) { return OutlineSample{2.0, x < 6 ? kUp : side}; });
    for (int x = 0; x < 12; ++x) EXPECT_EQ(equal.outlined(rule(1.0), x, 1), x == 5 || x == 6) << x;
    // The right face 1% farther (below the depth threshold): only the nearer left side.
    const Grid nearer(12, 3, [&](int x, int) { return OutlineSample{x < 6 ? 2.0 : 2.02, x < 6 ? kUp : side}; });
    for (int x = 0; x < 12; ++x) EXPECT_EQ(nearer.outlined(rule(1.0), x, 1), x == 5) << x;
    // 0.05% farther is within the 0.1% factor: both sides again.
    const Grid tie(12, 3, [&](int x, int) { return OutlineSample{x < 6 ? 2.0 : 2.001, x < 6 ? kUp : side}; });
    for (int x = 0; x < 12; ++x) EXPECT_EQ(tie.outlined(rule(1.0), x, 1), x == 5 || x == 6) << x;
    // 25 degrees is no crease.
    const glm::dvec3 tilted{std::sin(25.0 * kPi / 180.0), 0.0, std::cos(25.0 * kPi / 180.0)};
    const Grid soft(12, 3, [&](int x, int) { return OutlineSample{2.0, x < 6 ? kUp : tilted}; });
    EXPECT_EQ(soft.count(rule(1.0)), 0);
}

// ---------------------------------------------------------------- rendered scenes

Material matte(glm::dvec3 color) {
    Material m;
    m.color = color;
    m.k_specular = 0.0;
    return m;
}

// A 64x48 perspective view of a floor to the horizon (background above it) with a cube on it;
// a directional light. Objects: floor 0, cube 1.
Scene cubeOnFloor(double width_px) {
    Scene s;
    s.image.width = 64;
    s.image.height = 48;
    s.image.background = {0.3, 0.4, 0.5};
    s.image.outline = Outline{width_px, glm::dvec3(1.0, 0.0, 1.0)};
    s.ambient = glm::dvec3(0.2);
    s.camera.position = {0.6, 1.4, 3.0};
    s.camera.forward = glm::normalize(glm::dvec3(0.0, 0.5, 0.0) - s.camera.position);
    s.camera.fov_y_deg = 40.0;
    s.materials = {matte({0.6, 0.6, 0.6}), matte({0.8, 0.3, 0.2})};
    s.meshes.push_back(makePrimitive(PrimitiveKind::Plane, 1));
    s.meshes.push_back(makePrimitive(PrimitiveKind::Cube, 1));
    s.instances.push_back(Instance{.mesh = 0, .transform = glm::scale(glm::dmat4(1.0), glm::dvec3(200, 1, 200)),
                                   .material_override = 0, .object = 0});
    s.instances.push_back(Instance{.mesh = 1,
                                   .transform = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.5, 0)),
                                                            0.5, glm::dvec3(0, 1, 0)),
                                   .material_override = 1, .object = 1});
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::normalize(glm::dvec3(-0.4, -1.0, -0.5));
    light.intensity = glm::dvec3(0.9);
    s.lights.push_back(light);
    return s;
}

struct Rendered {
    ChannelImage image;
    int w, h;
    float at(const char* channel, int i, int j) const {
        return image.find(channel)->values[std::size_t(j) * w + i];
    }
    bool outline(int i, int j) const {
        return at("R", i, j) == 1.0f && at("G", i, j) == 0.0f && at("B", i, j) == 1.0f;
    }
};

Rendered renderOrFail(const Scene& s, int samples = 1) {
    auto image = renderReference(s, {.threads = 2, .progress = false, .samples = samples});
    EXPECT_TRUE(image.has_value()) << (image ? "" : image.error().message);
    return {image ? std::move(*image) : ChannelImage{}, s.image.width, s.image.height};
}

TEST(ReferenceOutline, CubeOnFloorIsOutlinedAtItsEdgesOnly) {
    const Scene s = cubeOnFloor(1.0);
    const Rendered r = renderOrFail(s);
    ASSERT_FALSE(r.image.channels.empty());
    Scene plain = s;
    plain.image.outline.reset();
    const Rendered without = renderOrFail(plain);
    int cube_outline = 0, floor_outline = 0, cube = 0;
    auto id = [&](int i, int j) { return int(r.at("object.X", i, j)); };
    for (int j = 0; j < r.h; ++j)
        for (int i = 0; i < r.w; ++i) {
            const std::string where = std::to_string(i) + "," + std::to_string(j);
            if (id(i, j) < 0) {
                EXPECT_FALSE(r.outline(i, j)) << where << ": background outlined";
                continue;
            }
            // Anything else within one pixel along the axes (what the rule looks at)?
            bool near_other = false;
            for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int x = i + di, y = j + dj;
                if (x >= 0 && y >= 0 && x < r.w && y < r.h && id(x, y) != id(i, j)) near_other = true;
            }
            if (r.outline(i, j)) {
                EXPECT_EQ(r.at("A", i, j), 1.0f);
                (id(i, j) == 1 ? cube_outline : floor_outline)++;
            } else {
                // Not outlined: the lit colour of the plain render, exactly.
                EXPECT_EQ(r.at("R", i, j), without.at("R", i, j)) << where;
            }
            if (id(i, j) == 0 && !near_other) {
                // The flat floor's interior, away from the horizon.
                bool near_sky = false;
                for (int dj = -1; dj <= 1; ++dj) near_sky |= j + dj >= 0 && j + dj < r.h && id(i, j + dj) < 0;
                if (!near_sky) {
                    EXPECT_FALSE(r.outline(i, j)) << where << ": flat floor outlined";
                }
            }
            if (id(i, j) == 1) {
                ++cube;
                // The cube's silhouette against the floor behind it or the sky: outlined.
                bool next_to_far = false;
                for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    const int x = i + di, y = j + dj;
                    if (x >= 0 && y >= 0 && x < r.w && y < r.h && id(x, y) < 0) next_to_far = true;
                }
                if (next_to_far) {
                    EXPECT_TRUE(r.outline(i, j)) << where << ": silhouette against the sky";
                }
            }
        }
    EXPECT_GT(cube, 100);
    // Silhouette and the cube's vertical crease edges: a good share of its pixels.
    EXPECT_GT(cube_outline, 30);
    EXPECT_LT(cube_outline, cube);
    // The floor is outlined only along the horizon and where it meets the cube's base (the
    // contact crease, on the floor's side where the floor is not behind).
    EXPECT_GT(floor_outline, 0);
}

TEST(ReferenceOutline, PixelAgreesWithRender) {
    const Scene s = cubeOnFloor(2.0);
    auto renderer = ReferenceRenderer::make(s, {.threads = 2, .progress = false});
    ASSERT_TRUE(renderer.has_value()) << renderer.error().message;
    const Rendered r = renderOrFail(s);
    int outlined = 0;
    for (int j = 0; j < s.image.height; j += 3)
        for (int i = 0; i < s.image.width; i += 2) {
            const ReferencePixel p = renderer->pixel(i, j);
            EXPECT_EQ(float(p.color.r), r.at("R", i, j)) << i << "," << j;
            EXPECT_EQ(p.outline_samples == 1, r.outline(i, j)) << i << "," << j;
            outlined += p.outline_samples;
        }
    EXPECT_GT(outlined, 10);
}

// --samples N: the rule runs on the grid N times larger with N x the width, so the outline
// covers about the same share of the image; each pixel takes the mean of its samples.
TEST(ReferenceOutline, SupersamplingAppliesTheRuleOnTheSampleGrid) {
    const Scene s = cubeOnFloor(1.0);
    auto one = ReferenceRenderer::make(s, {.threads = 2, .progress = false});
    auto three = ReferenceRenderer::make(s, {.threads = 2, .progress = false, .samples = 3});
    ASSERT_TRUE(one && three);
    const Rendered big = renderOrFail(s, 3);
    int samples_one = 0, samples_three = 0, partial = 0;
    for (int j = 0; j < s.image.height; ++j)
        for (int i = 0; i < s.image.width; ++i) {
            samples_one += one->pixel(i, j).outline_samples;
            const ReferencePixel p = three->pixel(i, j);
            samples_three += p.outline_samples;
            partial += p.outline_samples > 0 && p.outline_samples < 9;
            if (i % 7 == 0 && j % 5 == 0) {
                EXPECT_EQ(float(p.color.g), big.at("G", i, j)) << i << "," << j;
            }
        }
    // 9 samples a pixel, 3 x the width: the outlined area in pixels stays within ~25%.
    EXPECT_GT(samples_one, 50);
    EXPECT_NEAR(double(samples_three) / 9.0, double(samples_one), 0.25 * samples_one);
    EXPECT_GT(partial, 10) << "edges fall inside pixels on the finer grid";
}

}  // namespace
