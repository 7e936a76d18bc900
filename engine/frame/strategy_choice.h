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

// The cost model, fitted to `gbr bench` at 1280x720 on llvmpipe (docs/benchmarks.md, "auto"):
// deferred-naive costs about kNaiveNsPerPixelLight per pixel and point/spot light (its lean
// loop tests each light's reach, 0.5 to 0.9 ns per pair from 256 lights on), the culled
// strategies a nearly constant extra of about kCulledNsPerPixel per pixel over the work both
// share (depth bounds, binning, the list indirection). Deferred-naive is chosen while its
// estimate is the smaller: at 1280x720 up to 64 lights, where the measured rows cross.
inline constexpr double kNaiveNsPerPixelLight = 0.6;
inline constexpr double kCulledNsPerPixel = 38.4;

StrategyChoice chooseStrategy(const LightList& lights, int width, int height);

}  // namespace gbr
