// Reproducible light generators (the `generate` entries of SPEC 2).
//
// The same seed gives bit-identical lights on every platform and compiler: the random stream
// is splitmix64 and the u64 -> [0, 1) mapping is fixed here, never a std:: distribution
// (whose algorithms differ between standard libraries). docs/scene-format.md documents it.
#pragma once

#include "scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gbr {

// splitmix64 (Steele, Lea, Flood 2014; Vigna's reference code): state += golden gamma,
// then two xor-shift-multiply rounds.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next();
    // A double uniform in [0, 1): the top 53 bits of next() times 2^-53.
    double nextUnit();

private:
    std::uint64_t state_;
};

struct LightGenerator {
    // Every field of `prototype` except position and intensity is copied to each light.
    Light prototype;
    std::size_t count = 0;
    std::uint64_t seed = 0;
    glm::dvec3 box_min{0.0};
    glm::dvec3 box_max{0.0};
    glm::dvec3 intensity_min{1.0};  // equal to intensity_max for one fixed colour
    glm::dvec3 intensity_max{1.0};
};

// For each light, in order, draws six numbers u: position x, y, z then intensity r, g, b,
// each value = min + u * (max - min). The six are drawn even where min == max, so the
// positions do not depend on whether the intensity is fixed.
std::vector<Light> generateLights(const LightGenerator& generator);

}  // namespace gbr
