// `--lighting auto`'s cost model (frame/strategy_choice.h): the crossover it was fitted to and
// the choices on the rows of the benchmark run in docs/benchmarks.md, where auto must be
// within 1.25x of the fastest strategy (measured there: it picks the fastest or one within 1.09x).
#include "frame/strategy_choice.h"

#include <gtest/gtest.h>

namespace gbr {
namespace {

LightList localLights(std::size_t directional, std::size_t local) {
    LightList list;
    list.lights.resize(directional + local);
    list.ends = {std::uint32_t(directional), std::uint32_t(directional + local), std::uint32_t(directional + local)};
    return list;
}

TEST(StrategyChoice, FollowsTheBenchmarkRowsAt1280x720) {
    // The benchmark's rows: 1 to 32 lights were fastest with deferred-naive, 64 within 1.03x
    // of tiled, 128 and more fastest with clustered or tiled.
    for (std::size_t n : {1u, 16u, 32u, 64u})
        EXPECT_EQ(chooseStrategy(localLights(0, n), 1280, 720).strategy, LightingStrategy::DeferredNaive) << n;
    for (std::size_t n : {128u, 256u, 1024u, 4096u, 16384u, 65536u})
        EXPECT_EQ(chooseStrategy(localLights(0, n), 1280, 720).strategy, LightingStrategy::Clustered) << n;
}

TEST(StrategyChoice, CrossoverAt64LightsAt1280x720AndDirectionalLightsDoNotCount) {
    EXPECT_EQ(chooseStrategy(localLights(3, 64), 1280, 720).strategy, LightingStrategy::DeferredNaive);
    EXPECT_EQ(chooseStrategy(localLights(0, 65), 1280, 720).strategy, LightingStrategy::Clustered);
    EXPECT_EQ(chooseStrategy(localLights(1000, 0), 1280, 720).strategy, LightingStrategy::DeferredNaive);
}

TEST(StrategyChoice, TheReasonNamesTheEstimates) {
    const StrategyChoice c = chooseStrategy(localLights(0, 1024), 1280, 720);
    EXPECT_NE(c.reason.find("1024 point/spot lights at 1280x720"), std::string::npos) << c.reason;
    EXPECT_NE(c.reason.find("culled ~35 ms"), std::string::npos) << c.reason;
}

}  // namespace
}  // namespace gbr
