// Reproducible light generators (the `generate` entries of SPEC 2; LightGenerator itself is
// declared in scene/scene.h, where the Scene keeps it beside the lights it expanded to).
//
// The same seed gives bit-identical lights on every platform and compiler: the random stream
// is splitmix64 and the u64 -> [0, 1) mapping is fixed here, never a std:: distribution
// (whose algorithms differ between standard libraries). docs/scene-format.md documents it.
#pragma once

#include "scene/scene.h"
#include "util/error.h"

#include <cstddef>
#include <cstdint>
#include <optional>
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

// For each light, in order, draws six numbers u: position x, y, z then intensity r, g, b
// (or hue, saturation, value), each value = min + u * (max - min). The six are drawn even
// where min == max, so the positions do not depend on the intensity form. Range and
// attenuation are those of generatorPrototype().
std::vector<Light> generateLights(const LightGenerator& generator);

// The light every generated one copies apart from position and intensity: the prototype
// with `range` solved from range_density and `attenuation` scaled from relative_attenuation.
Light generatorPrototype(const LightGenerator& generator);

// RGB of hue (degrees, any value; taken modulo 360), saturation in [0, 1] and value >= 0
// (the largest channel), by the usual hexcone formula.
glm::dvec3 hsvToRgb(const glm::dvec3& hsv);

// The model behind range_density: the expected number of the generator's lights that reach
// a point of the plane y = floor_y lying inside the box's x/z footprint, away from its edges,
// if each light reaches up to `range` (within its cone for spots). Lights are uniform in the
// box, so this is count / (x/z area) times the mean over the box's heights of the area of
// the plane one light at that height reaches.
double expectedLightsPerPoint(const LightGenerator& generator, double range);

// The range at which expectedLightsPerPoint is range_density->lights_per_point. Spots whose
// cones cut the plane in bounded patches cover at most a fixed share of it whatever their
// range: when that share is below the target, the range at which they cover all of it (so the
// density is then as high as the cones allow). nullopt when no range reaches the plane (a box
// without x/z extent, spots that point away from it) or, for lights whose reach is not
// bounded by a cone, when no finite range gives the target.
std::optional<double> rangeForDensity(const LightGenerator& generator);

// Sets the generators' counts so that the scene holds `total_lights` lights (single lights
// stay and count towards the total; the generators share the rest in proportion to their
// counts in the file, largest remainder first) and regenerates them: light i of a generator
// is the same light at every count, and density-driven ranges follow the new count. Errors
// (BadInput) when the scene has no generator, when its single lights alone exceed the total,
// or when the total exceeds kMaxLights.
Result<void> rescaleGenerators(Scene& scene, std::size_t total_lights);

}  // namespace gbr
