#include "scene/light_generator.h"

#include "util/pi.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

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

bool pointsStraightDown(const glm::dvec3& direction) {
    return std::fabs(direction.x) < 1e-12 && std::fabs(direction.z) < 1e-12 && direction.y < 0.0;
}

// The area of the plane reached by one light `height` above it (negative: below), within
// `range` and, for spots, within the cone.
double reachedArea(const Light& light, double height, double range) {
    const double disc = range * range - height * height;  // squared radius of the sphere's cut
    if (disc <= 0.0) return 0.0;
    if (!lightKind(light.type).coned) return kPi * disc;
    const double cutoff = glm::radians(light.cutoff_deg);
    if (pointsStraightDown(light.direction)) {
        // The cone cuts the plane below in a disc of radius height * tan(cutoff).
        if (height <= 0.0) return 0.0;
        const double cone = height * std::sin(cutoff) / std::cos(cutoff);
        return kPi * std::min(disc, cone * cone);
    }
    // Any other direction: midpoint rule on a polar grid over the sphere's disc.
    constexpr int kRadial = 48, kAround = 96;
    const double outer = std::sqrt(disc), cos_cutoff = std::cos(cutoff);
    double area = 0.0;
    for (int i = 0; i < kRadial; ++i) {
        const double rho = outer * (i + 0.5) / kRadial;
        for (int j = 0; j < kAround; ++j) {
            const double phi = 2.0 * kPi * (j + 0.5) / kAround;
            const glm::dvec3 to_point(rho * std::cos(phi), -height, rho * std::sin(phi));
            if (glm::dot(to_point, light.direction) >= glm::length(to_point) * cos_cutoff)
                area += rho;
        }
    }
    return area * (outer / kRadial) * (2.0 * kPi / kAround);
}

double footprintArea(const LightGenerator& g) {
    return (g.box_max.x - g.box_min.x) * (g.box_max.z - g.box_min.z);
}

}  // namespace

glm::dvec3 hsvToRgb(const glm::dvec3& hsv) {
    const double h = std::fmod(std::fmod(hsv.x, 360.0) + 360.0, 360.0) / 60.0;
    const double chroma = hsv.z * hsv.y;
    const double x = chroma * (1.0 - std::fabs(std::fmod(h, 2.0) - 1.0));
    const double m = hsv.z - chroma;
    glm::dvec3 rgb;
    switch (std::min(int(h), 5)) {
    case 0: rgb = {chroma, x, 0.0}; break;
    case 1: rgb = {x, chroma, 0.0}; break;
    case 2: rgb = {0.0, chroma, x}; break;
    case 3: rgb = {0.0, x, chroma}; break;
    case 4: rgb = {x, 0.0, chroma}; break;
    default: rgb = {chroma, 0.0, x}; break;
    }
    return rgb + m;
}

double expectedLightsPerPoint(const LightGenerator& generator, double range) {
    const double area = footprintArea(generator);
    if (!(area > 0.0) || generator.count == 0) return 0.0;
    const double floor_y = generator.range_density ? generator.range_density->floor_y : 0.0;
    const double low = generator.box_min.y - floor_y, high = generator.box_max.y - floor_y;
    double mean_area;
    if (high <= low) {
        mean_area = reachedArea(generator.prototype, low, range);
    } else {
        constexpr int kHeights = 256;
        double sum = 0.0;
        for (int i = 0; i < kHeights; ++i)
            sum += reachedArea(generator.prototype, low + (high - low) * (i + 0.5) / kHeights, range);
        mean_area = sum / kHeights;
    }
    return double(generator.count) * mean_area / area;
}

// The range beyond which a spot lights no more of the plane: its cone's footprint is bounded
// when the cone's edge nearest the horizon still points down, and the farthest footprint point
// of the highest light is height / cos(that edge's angle from straight down) away.
std::optional<double> saturatingRange(const LightGenerator& generator, double floor_y) {
    const Light& light = generator.prototype;
    if (!lightKind(light.type).coned) return std::nullopt;
    const double from_down = std::acos(std::clamp(-light.direction.y, -1.0, 1.0));
    const double edge = from_down + glm::radians(light.cutoff_deg);
    const double height = generator.box_max.y - floor_y;
    if (edge >= glm::radians(89.0) || height <= 0.0) return std::nullopt;
    return height / std::cos(edge) * (1.0 + 1e-9);
}

std::optional<double> rangeForDensity(const LightGenerator& generator) {
    if (!generator.range_density || generator.count == 0 || !(footprintArea(generator) > 0.0))
        return std::nullopt;
    const double target = generator.range_density->lights_per_point;
    const auto expected = [&](double range) { return expectedLightsPerPoint(generator, range); };
    double low = 0.0, high = 1.0;
    if (const auto saturating = saturatingRange(generator, generator.range_density->floor_y)) {
        high = *saturating;
        if (expected(high) <= 0.0) return std::nullopt;
        if (expected(high) < target) return high;  // the cones cover all they can
    } else {
        while (expected(high) < target) {
            low = high;
            high *= 2.0;
            if (high > 1e15) return std::nullopt;
        }
    }
    // The expected count grows with the range: bisect to double precision.
    for (int i = 0; i < 200 && high - low > 1e-12 * high; ++i) {
        const double mid = 0.5 * (low + high);
        (expected(mid) < target ? low : high) = mid;
    }
    return high;
}

Light generatorPrototype(const LightGenerator& generator) {
    Light light = generator.prototype;
    if (generator.range_density)
        if (auto range = rangeForDensity(generator)) light.range = *range;
    if (generator.relative_attenuation && light.range) {
        const double r = *light.range;
        const glm::dvec3& abc = *generator.relative_attenuation;
        light.attenuation = {abc.x, abc.y / r, abc.z / (r * r)};
    }
    return light;
}

std::vector<Light> generateLights(const LightGenerator& generator) {
    std::vector<Light> lights;
    lights.reserve(generator.count);
    const Light prototype = generatorPrototype(generator);
    SplitMix64 random(generator.seed);
    for (std::size_t i = 0; i < generator.count; ++i) {
        Light light = prototype;
        light.position = drawInBox(random, generator.box_min, generator.box_max);
        light.intensity = drawInBox(random, generator.intensity_min, generator.intensity_max);
        if (generator.hsv) light.intensity = hsvToRgb(light.intensity);
        lights.push_back(light);
    }
    return lights;
}

Result<void> rescaleGenerators(Scene& scene, std::size_t total_lights) {
    if (scene.generators.empty())
        return badInput(scene.source + ": the scene has no light generators to rescale");
    if (total_lights > kMaxLights)
        return badInput(scene.source + ": " + std::to_string(total_lights) +
                        " lights exceed the limit of " + std::to_string(kMaxLights));
    std::size_t generated = 0, weight = 0;
    for (const LightGenerator& g : scene.generators) {
        generated += g.count;
        weight += g.count_in_file;
    }
    const std::size_t singles = scene.lights.size() - generated;
    if (total_lights < singles)
        return badInput(scene.source + ": cannot rescale to " + std::to_string(total_lights) +
                        " lights: the scene's " + std::to_string(singles) +
                        " single lights alone are more");

    // Largest-remainder shares of what the single lights leave.
    const std::size_t share = total_lights - singles;
    std::vector<std::size_t> counts(scene.generators.size());
    std::vector<double> remainders(scene.generators.size());
    std::size_t assigned = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        const double exact = weight > 0 ? double(share) * double(scene.generators[i].count_in_file) / double(weight)
                                        : double(share) / double(counts.size());
        counts[i] = std::size_t(std::floor(exact));
        remainders[i] = exact - double(counts[i]);
        assigned += counts[i];
    }
    std::vector<std::size_t> order(counts.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return remainders[a] > remainders[b]; });
    for (std::size_t k = 0; assigned < share; ++k, ++assigned) ++counts[order[k % order.size()]];

    // Rebuild the list in file order: single lights where they were, each generator's
    // lights regenerated in its place.
    std::vector<std::size_t> by_position(scene.generators.size());
    std::iota(by_position.begin(), by_position.end(), std::size_t(0));
    std::sort(by_position.begin(), by_position.end(), [&](std::size_t a, std::size_t b) {
        return scene.generators[a].first_light < scene.generators[b].first_light;
    });
    std::vector<Light> lights;
    lights.reserve(total_lights);
    std::size_t next_old = 0;
    for (std::size_t i : by_position) {
        LightGenerator& g = scene.generators[i];
        lights.insert(lights.end(), scene.lights.begin() + std::ptrdiff_t(next_old),
                      scene.lights.begin() + std::ptrdiff_t(g.first_light));
        next_old = g.first_light + g.count;
        g.count = counts[i];
        g.first_light = lights.size();
        const std::vector<Light> fresh = generateLights(g);
        lights.insert(lights.end(), fresh.begin(), fresh.end());
    }
    lights.insert(lights.end(), scene.lights.begin() + std::ptrdiff_t(next_old), scene.lights.end());
    scene.lights = std::move(lights);
    return {};
}

}  // namespace gbr
