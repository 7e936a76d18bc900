#include "frame/strategy_choice.h"

#include <cstdio>

namespace gbr {

StrategyChoice chooseStrategy(const LightList& lights, int width, int height) {
    const std::size_t local = lights.lights.size() - lights.unboundedEnd();  // point and spot
    const double pixels = double(width) * double(height);
    const double naive_ms = kNaiveNsPerPixelLight * pixels * double(local) * 1e-6;
    const double culled_ms = kCulledNsPerPixel * pixels * 1e-6;
    char estimate[160];
    std::snprintf(estimate, sizeof estimate, "%zu point/spot lights at %dx%d: looping over all ~%.0f ms, culled ~%.0f ms",
                  local, width, height, naive_ms, culled_ms);
    if (naive_ms <= culled_ms)
        return {LightingStrategy::DeferredNaive, std::string(estimate) + " (cost model, docs/benchmarks.md)"};
    // Clustered: its depth slices keep the lists tight where tiles span depth discontinuities;
    // tiled was within 1.1x of it on every benchmark row, volumes 2.5x to 3.6x slower.
    return {LightingStrategy::Clustered,
            std::string(estimate) + ": per-cluster lists (cost model, docs/benchmarks.md)"};
}

}  // namespace gbr
