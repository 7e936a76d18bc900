// No silent clamp (issue 23, item 7): an outline wider than the outline pass draws
// (kMaxOutlineWidthPx, util/outline_rule.h) is capped, and the frame plan says so, naming the
// requested and the drawn width; at or below the cap there is no warning.
#include "frame/frame_plan.h"
#include "util/outline_rule.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace gbr;

namespace {

Scene sceneWithOutline(std::optional<double> width_px) {
    Scene s;
    s.materials.push_back(Material{});
    s.meshes.push_back(Mesh{});
    s.instances.push_back(Instance{});
    if (width_px) s.image.outline = Outline{*width_px, glm::dvec3(0.0)};
    return s;
}

std::vector<std::string> outlineWarnings(std::optional<double> width_px) {
    const FramePlan plan = decideFrame(sceneWithOutline(width_px),
                                       {.strategy = LightingStrategy::DeferredNaive}, LightList{});
    std::vector<std::string> out;
    std::copy_if(plan.warnings.begin(), plan.warnings.end(), std::back_inserter(out),
                 [](const std::string& w) { return w.find("outline") != std::string::npos; });
    return out;
}

TEST(OutlineWidthWarning, WidthAboveTheCapIsNamedWithTheDrawnWidth) {
    const auto warnings = outlineWarnings(40.0);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("width_px 40 "), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("drawn 32 px wide"), std::string::npos) << warnings[0];
    EXPECT_EQ(outlineWarnings(1e6).size(), 1u);
    EXPECT_EQ(outlineWarnings(32.5).size(), 1u);  // rounds to 33: clamped
}

TEST(OutlineWidthWarning, WidthAtOrBelowTheCapOrNoOutlineWarnsNothing) {
    EXPECT_TRUE(outlineWarnings(std::nullopt).empty());
    EXPECT_TRUE(outlineWarnings(1.0).empty());
    EXPECT_TRUE(outlineWarnings(double(kMaxOutlineWidthPx)).empty());
    EXPECT_TRUE(outlineWarnings(32.4).empty());  // drawn 32: what lround gives, no clamp
}

}  // namespace
