// `--lighting auto`: the strategy a cost model fitted to this machine's benchmark predicts to
// be fastest (docs/benchmarks.md, "auto"), with the reason --explain prints.
#pragma once

#include "frame/frame_plan.h"

#include <string>

namespace gbr {

struct StrategyChoice {
    LightingStrategy strategy = LightingStrategy::DeferredNaive;
    std::string reason;
};

// At or below this many point and spot lights, deferred-naive is chosen.
inline constexpr std::size_t kFewLocalLights = 8;

StrategyChoice chooseStrategy(const LightList& lights, int width, int height);

}  // namespace gbr
