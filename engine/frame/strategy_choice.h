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

// The cost model, fitted to `gbr bench` at 1280x720 on llvmpipe (docs/benchmarks.md):
// deferred-naive costs about kNaiveNsPerPixelLight per pixel and point/spot light (9.6 ns per
// evaluated pair at the benchmark scene's 69% coverage), culled strategies a nearly constant
// extra of about kCulledNsPerPixel per pixel (depth bounds, binning, list indirection and
// their own lights per pixel, 16 to 64 by the benchmark's design). Deferred-naive is chosen
// while its estimate is the smaller: at 1280x720 up to 21 lights.
inline constexpr double kNaiveNsPerPixelLight = 6.6;
inline constexpr double kCulledNsPerPixel = 140.0;

StrategyChoice chooseStrategy(const LightList& lights, int width, int height);

}  // namespace gbr
