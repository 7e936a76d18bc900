// The shadow-map plan (engine/frame/shadow_plan.h), GL-free: which lights get a map, the
// layers and records, and --shadow-budget: the largest maps halved until the maps fit, then
// the last lights without one, each named in the plan's cuts; never more bytes than the budget.
#include "frame/shadow_plan.h"

#include <gtest/gtest.h>

namespace gbr {
namespace {

Light spotLight(double x, int map_size) {
    Light l;
    l.type = LightType::Spot;
    l.position = {x, 3.0, 0.0};
    l.direction = {0.0, -1.0, 0.0};
    l.shadow.casts = true;
    l.shadow.map_size = map_size;
    return l;
}

struct Planned {
    LightList list;
    ShadowPlan plan;
};

Planned plan(const std::vector<Light>& lights, std::size_t budget) {
    Camera camera;
    const ViewSetup view = makeViewSetup(camera, 160, 90);
    Planned p;
    p.list = buildLightList(lights, view.view, ViewFrustum{}, 1e-3);
    SceneBox box;
    box.min = glm::dvec3(-5.0, 0.0, -5.0);
    box.max = glm::dvec3(5.0, 2.0, 5.0);
    box.empty = false;
    p.plan = planShadowMaps(lights, p.list, view, box, budget);
    return p;
}

constexpr std::size_t kMB = std::size_t(1) << 20;

// The light list puts each kind's casting lights first, in input order, then the others:
// the shaders give [begin, casting_ends) the lookup and the rest none.
TEST(ShadowPlan, TheLightListPutsEachKindsCastingLightsFirst) {
    Light plain_spot = spotLight(0.0, 512);
    plain_spot.shadow.casts = false;
    Light point;
    point.position = {0.0, 2.0, 0.0};
    Light casting_point = point;
    casting_point.shadow.casts = true;
    // Input: plain spot 0, casting spot 1, plain point 2, casting point 3, casting spot 4.
    const std::vector<Light> lights = {plain_spot, spotLight(1.0, 512), point, casting_point, spotLight(2.0, 256)};
    const Planned p = plan(lights, 512 * kMB);
    const std::vector<std::uint32_t> want_source = {3, 2, 1, 4, 0};  // points, then spots
    EXPECT_EQ(p.list.source, want_source);
    EXPECT_EQ(p.list.casting_ends[kindIndex(LightType::Directional)], 0u);
    EXPECT_EQ(p.list.casting_ends[kindIndex(LightType::Point)], 1u);
    EXPECT_EQ(p.list.casting_ends[kindIndex(LightType::Spot)], 4u);
    ASSERT_EQ(p.plan.maps.size(), 3u);
    for (std::size_t i = 0; i < p.list.lights.size(); ++i)
        EXPECT_EQ(p.list.lights[i].extras.x >= 0.0f, lights[p.list.source[i]].shadow.casts) << i;
}

// The records fill one uniform block: past kMaxShadowMaps casting lights the rest get none,
// and the cut says why (not the budget).
TEST(ShadowPlan, LightsPastTheMostMapsAFrameHasGetNoneAndAreNamed) {
    std::vector<Light> lights;
    for (int i = 0; i < kMaxShadowMaps + 2; ++i) lights.push_back(spotLight(0.01 * i, 64));
    const Planned p = plan(lights, 512 * kMB);
    EXPECT_EQ(p.plan.maps.size(), std::size_t(kMaxShadowMaps));
    EXPECT_EQ(p.plan.records.size(), std::size_t(kMaxShadowMaps) * kShadowRecordVec4s);
    ASSERT_EQ(p.plan.cuts.size(), 2u);
    for (const ShadowBudgetCut& c : p.plan.cuts) {
        EXPECT_TRUE(c.map_limit);
        EXPECT_EQ(c.given, 0);
        EXPECT_GE(c.scene_light, std::size_t(kMaxShadowMaps));
    }
}

TEST(ShadowPlan, EveryCastingLightGetsAMapAndItsIndex) {
    std::vector<Light> lights = {spotLight(0.0, 512), spotLight(1.0, 256)};
    Light point;
    point.position = {0.0, 2.0, 0.0};
    point.shadow.casts = true;
    point.shadow.map_size = 128;
    lights.push_back(point);
    Light plain = spotLight(2.0, 512);
    plain.shadow.casts = false;
    lights.push_back(plain);
    const Planned p = plan(lights, 512 * kMB);
    ASSERT_EQ(p.plan.maps.size(), 3u);
    EXPECT_EQ(p.plan.layers.size(), 1u + 1u + 6u) << "a spot's view each, a point light's six faces";
    EXPECT_EQ(p.plan.array_size, 512);
    EXPECT_EQ(p.plan.records.size(), 3u * kShadowRecordVec4s);
    EXPECT_TRUE(p.plan.cuts.empty());
    int with_map = 0;
    for (std::size_t i = 0; i < p.list.lights.size(); ++i) {
        const float index = p.list.lights[i].extras.x;
        if (index < 0.0f) {
            EXPECT_FALSE(lights[p.list.source[i]].shadow.casts);
            continue;
        }
        ++with_map;
        EXPECT_EQ(p.plan.maps[std::size_t(index)].light, i);
    }
    EXPECT_EQ(with_map, 3);
}

TEST(ShadowPlan, TheBudgetHalvesTheLargestMapsFirst) {
    // 2048 + 512 with their depth buffer: 3 layers of 16 MB > 40 MB; halving the 2048 to 1024
    // makes 3 x 4 MB.
    const Planned p = plan({spotLight(0.0, 2048), spotLight(1.0, 512)}, 40 * kMB);
    ASSERT_EQ(p.plan.maps.size(), 2u);
    EXPECT_EQ(p.plan.maps[0].size, 1024);
    EXPECT_EQ(p.plan.maps[1].size, 512);
    ASSERT_EQ(p.plan.cuts.size(), 1u);
    EXPECT_EQ(p.plan.cuts[0].scene_light, 0u);
    EXPECT_EQ(p.plan.cuts[0].asked, 2048);
    EXPECT_EQ(p.plan.cuts[0].given, 1024);
    EXPECT_LE(p.plan.bytes(), 40 * kMB);
}

TEST(ShadowPlan, PastTheSmallestMapsTheLastLightsGetNone) {
    // Three 64 x 64 layers and the depth buffer take 64 KB: a 50 KB budget holds two.
    const Planned p = plan({spotLight(0.0, 64), spotLight(1.0, 64), spotLight(2.0, 64)}, 50 * 1024);
    ASSERT_EQ(p.plan.maps.size(), 2u);
    ASSERT_EQ(p.plan.cuts.size(), 1u);
    EXPECT_EQ(p.plan.cuts[0].scene_light, 2u);
    EXPECT_EQ(p.plan.cuts[0].given, 0);
    EXPECT_LE(p.plan.bytes(), std::size_t(50 * 1024));
    EXPECT_EQ(p.list.lights[2].extras.x, kNoShadowMap) << "the light without a map is unshadowed";

    const Planned none = plan({spotLight(0.0, 2048)}, 0);
    EXPECT_TRUE(none.plan.empty());
    ASSERT_EQ(none.plan.cuts.size(), 1u);
    EXPECT_EQ(none.plan.cuts[0].given, 0);
}

}  // namespace
}  // namespace gbr
