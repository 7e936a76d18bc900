#include "scene/light_generator.h"

#include <cmath>

namespace gbr {

std::uint64_t SplitMix64::next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

double SplitMix64::nextUnit() {
    return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

namespace {

// min + u * (max - min), kept inside [min, max] against rounding of the product.
double lerpInside(double min, double max, double u) {
    const double value = min + u * (max - min);
    return std::fmin(std::fmax(value, min), max);
}

glm::dvec3 drawInBox(SplitMix64& random, const glm::dvec3& min, const glm::dvec3& max) {
    glm::dvec3 value;
    for (int i = 0; i < 3; ++i) value[i] = lerpInside(min[i], max[i], random.nextUnit());
    return value;
}

}  // namespace

std::vector<Light> generateLights(const LightGenerator& generator) {
    std::vector<Light> lights;
    lights.reserve(generator.count);
    SplitMix64 random(generator.seed);
    for (std::size_t i = 0; i < generator.count; ++i) {
        Light light = generator.prototype;
        light.position = drawInBox(random, generator.box_min, generator.box_max);
        light.intensity = drawInBox(random, generator.intensity_min, generator.intensity_max);
        lights.push_back(light);
    }
    return lights;
}

}  // namespace gbr
