#include "frame/strategy_choice.h"

namespace gbr {

StrategyChoice chooseStrategy(const LightList& lights, int width, int height) {
    const std::size_t local = lights.lights.size() - lights.directional_end;  // point and spot
    (void)width;
    (void)height;
    // Culling costs a depth readback and a CPU binning (about 3 ms plus 0.6 us per light at
    // 1280x720 here); below a handful of local lights looping over all of them is cheaper.
    if (local <= kFewLocalLights)
        return {LightingStrategy::DeferredNaive,
                std::to_string(local) + " point/spot lights: looping over all costs less than culling"};
    return {LightingStrategy::Clustered,
            std::to_string(local) + " point/spot lights: per-cluster lists evaluate only the lights near each surface"};
}

}  // namespace gbr
