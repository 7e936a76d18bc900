// The `lights` section of gbr-scene/1 (SPEC 2, 4.1): single lights and generators.
#include "scene/scene_json_sections.h"

#include "scene/light_generator.h"

#include <algorithm>
#include <cmath>

namespace gbr::scene_json {
namespace {

const char* typeName(LightType type) { return lightKind(type).name; }

Result<LightType> readLightType(const Node& node) {
    GBR_TRY_ASSIGN(const std::string name, readString(node));
    if (const LightKind* kind = lightKindNamed(name)) return kind->type;
    return node.error("unknown light type '" + name + "' (expected " + lightKindNameList() + ")");
}

// The keys describing how a light of `type` shines, shared by lights and generators: what its
// row of kLightKinds says it has.
std::vector<std::string_view> shapeKeys(LightType type) {
    const LightKind& kind = lightKind(type);
    std::vector<std::string_view> keys;
    if (kind.aimed) keys.push_back("direction");
    if (kind.attenuated) keys.insert(keys.end(), {"attenuation", "range"});
    if (kind.coned) keys.insert(keys.end(), {"cutoff_deg", "exponent", "inner_deg"});
    if (kind.shadows) keys.push_back("shadow");
    return keys;
}

constexpr std::string_view kAllShapeKeys[] = {"position", "direction", "attenuation", "range",
                                              "cutoff_deg", "exponent", "inner_deg", "shadow"};

// A light key that exists but not for this type gets a clearer message than "unknown key".
Result<void> rejectKeysOfOtherTypes(const Node& node, LightType type, bool is_generator) {
    auto own = shapeKeys(type);
    if (!is_generator && lightKind(type).positioned) own.push_back("position");
    for (std::string_view key : kAllShapeKeys) {
        if (!node.find(key) || std::find(own.begin(), own.end(), key) != own.end()) continue;
        const std::string problem =
            is_generator && key == "position"
                ? "does not apply to light generators (positions are drawn from box)"
                : "does not apply to " + std::string(typeName(type)) + " lights";
        return errorAt(node.file(), node.childPath(key), problem);
    }
    return {};
}

// SPEC 4.5's `shadow`: true or false, or {"map_size": N, "filter": "hard"|"pcf", "pcf_taps": K},
// which casts with the defaults for what it leaves out (docs/shadows.md).
Result<LightShadow> readShadow(const Node& node) {
    LightShadow shadow;
    if (node.json().is_boolean()) {
        shadow.casts = node.json().get<bool>();
        return shadow;
    }
    if (!node.json().is_object())
        return node.error("expected true, false or an object {map_size, filter, pcf_taps}, got " +
                          describeType(node.json()));
    GBR_TRY(checkObject(node, {"map_size", "filter", "pcf_taps"}));
    shadow.casts = true;
    if (auto size = node.find("map_size")) {
        GBR_TRY_ASSIGN(const long long texels, readInteger(*size, kMinShadowMapSize, kMaxShadowMapSize));
        if ((texels & (texels - 1)) != 0)
            return size->error("must be a power of two (64, 128, ..., 8192), got " + std::to_string(texels));
        shadow.map_size = int(texels);
    }
    if (auto filter = node.find("filter")) {
        GBR_TRY_ASSIGN(const std::string name, readString(*filter));
        if (name == "hard") shadow.filter = ShadowFilter::Hard;
        else if (name == "pcf") shadow.filter = ShadowFilter::Pcf;
        else return filter->error("unknown filter '" + name + "' (expected hard or pcf)");
    }
    if (auto taps = node.find("pcf_taps")) {
        GBR_TRY_ASSIGN(const long long k, readInteger(*taps, 1, kMaxPcfTaps));
        if (k % 2 == 0)
            return taps->error("must be odd (a kernel centred on the texel: 1, 3, 5, 7 or 9), got " +
                               std::to_string(k));
        shadow.pcf_taps = int(k);
    }
    return shadow;
}

Result<glm::dvec3> readAttenuation(const Node& node) {
    GBR_TRY_ASSIGN(const glm::dvec3 abc, readVec3(node));
    if (abc.x < 0.0 || abc.y < 0.0 || abc.z < 0.0 || abc == glm::dvec3(0.0))
        return node.error("coefficients must be >= 0 and not all zero");
    return abc;
}

// Direction, attenuation, range and cone of `light.type`; `is_generator`: the direction is
// optional (generated lights point down unless told otherwise), and an object as attenuation
// or range is left to readGeneratorRange.
Result<void> readShape(const Node& node, Light& light, bool is_generator) {
    const bool direction_required = !is_generator;
    const auto plain = [&](std::string_view key) -> std::optional<Node> {
        auto value = node.find(key);
        if (value && is_generator && value->json().is_object()) return std::nullopt;
        return value;
    };
    const LightKind& kind = lightKind(light.type);
    light.attenuation = {kind.default_attenuation[0], kind.default_attenuation[1], kind.default_attenuation[2]};
    if (auto shadow = node.find("shadow"); shadow && kind.shadows) {
        GBR_TRY_ASSIGN(light.shadow, readShadow(*shadow));
    }
    if (kind.aimed) {
        if (auto direction = node.find("direction")) {
            GBR_TRY_ASSIGN(light.direction, readDirection(*direction));
        } else if (direction_required) {
            return errorAt(node.file(), node.childPath("direction"),
                           "required key is missing (a " + std::string(typeName(light.type)) +
                               " light needs a direction)");
        }
    }
    if (!kind.attenuated) return {};

    if (auto attenuation = plain("attenuation")) {
        GBR_TRY_ASSIGN(light.attenuation, readAttenuation(*attenuation));
    }
    if (auto range = plain("range"); range && !range->json().is_null()) {
        GBR_TRY_ASSIGN(light.range, readNumber(*range, above(0.0)));
    }
    if (!kind.coned) return {};

    if (auto cutoff = node.find("cutoff_deg")) {
        GBR_TRY_ASSIGN(light.cutoff_deg, readNumber(*cutoff, Interval{0.0, 90.0, true, false}));
    }
    const auto exponent = node.find("exponent");
    if (exponent) {
        GBR_TRY_ASSIGN(light.exponent, readNumber(*exponent, atLeast(0.0)));
    }
    if (auto inner = node.find("inner_deg")) {
        if (exponent)
            return inner->error("inner_deg (smooth cone) and exponent (cosine power) are "
                                "alternatives; give one");
        GBR_TRY_ASSIGN(light.inner_deg, readNumber(*inner, Interval{0.0, light.cutoff_deg, false, true}));
    }
    return {};
}

Result<void> checkLightCount(const Node& where, std::size_t existing, std::size_t added) {
    if (added > kMaxLights || existing + added > kMaxLights)
        return where.error("the scene would have " + std::to_string(existing + added) +
                           " lights, more than the limit of " + std::to_string(kMaxLights));
    return {};
}

Result<void> readSingleLight(const Node& node, Scene& scene) {
    GBR_TRY_ASSIGN(const Node type_node, node.require("type"));
    Light light;
    GBR_TRY_ASSIGN(light.type, readLightType(type_node));
    GBR_TRY(rejectKeysOfOtherTypes(node, light.type, /*is_generator=*/false));
    std::vector<std::string_view> keys = {"type", "intensity"};
    if (lightKind(light.type).positioned) keys.push_back("position");
    for (std::string_view key : shapeKeys(light.type)) keys.push_back(key);
    GBR_TRY(checkObject(node, keys));

    if (lightKind(light.type).positioned) {
        GBR_TRY_ASSIGN(const Node position, node.require("position"));
        GBR_TRY_ASSIGN(light.position, readVec3(position));
    }
    if (auto intensity = node.find("intensity")) {
        GBR_TRY_ASSIGN(light.intensity, readVec3(*intensity, atLeast(0.0)));
    }
    GBR_TRY(readShape(node, light, /*is_generator=*/false));
    GBR_TRY(checkLightCount(node, scene.lights.size(), 1));
    scene.lights.push_back(light);
    return {};
}

struct Bounds {
    glm::dvec3 min, max;
};

Result<Bounds> readBounds(const Node& node, const Interval& components) {
    GBR_TRY(checkObject(node, {"min", "max"}));
    GBR_TRY_ASSIGN(const Node min_node, node.require("min"));
    GBR_TRY_ASSIGN(const Node max_node, node.require("max"));
    Bounds bounds;
    GBR_TRY_ASSIGN(bounds.min, readVec3(min_node, components));
    GBR_TRY_ASSIGN(bounds.max, readVec3(max_node, components));
    if (glm::any(glm::greaterThan(bounds.min, bounds.max)))
        return node.error("min " + formatVec3(bounds.min) + " must be <= max " +
                          formatVec3(bounds.max) + " in every component");
    return bounds;
}

// hsv: { "min": [h, s, v], "max": [h, s, v] }: hue in degrees [0, 360], saturation in [0, 1],
// value (the largest channel) >= 0.
Result<Bounds> readHsvBounds(const Node& node) {
    GBR_TRY_ASSIGN(const Bounds bounds, readBounds(node, atLeast(0.0)));
    for (const char* key : {"min", "max"}) {
        const glm::dvec3& hsv = std::string_view(key) == "min" ? bounds.min : bounds.max;
        if (hsv.x > 360.0 || hsv.y > 1.0)
            return errorAt(node.file(), node.childPath(key),
                           "hue must be in [0, 360] degrees and saturation in [0, 1], got " +
                               formatVec3(hsv));
    }
    return bounds;
}

// The generator-only forms: "range": {"lights_per_point": N, "floor_y": Y} solves the range
// from the count (light_generator.h, rangeForDensity), and "attenuation":
// {"relative_to_range": [a, b, c]} measures distances in units of the range.
Result<void> readGeneratorRange(const Node& node, LightGenerator& generator,
                                std::vector<std::string>& notes) {
    auto range = node.find("range");
    if (range && range->json().is_object()) {
        GBR_TRY(checkObject(*range, {"lights_per_point", "floor_y"}));
        GBR_TRY_ASSIGN(const Node per_point, range->require("lights_per_point"));
        LightGenerator::RangeDensity density;
        GBR_TRY_ASSIGN(density.lights_per_point, readNumber(per_point, above(0.0)));
        if (auto floor_y = range->find("floor_y")) {
            GBR_TRY_ASSIGN(density.floor_y, readNumber(*floor_y));
        }
        generator.range_density = density;
        const auto solved = rangeForDensity(generator);
        if (!solved)
            return range->error("no range gives " + formatNumber(density.lights_per_point) +
                                " lights per point of the plane y = " +
                                formatNumber(density.floor_y) +
                                " (the box needs an extent in x and z, and the lights must be "
                                "able to reach the plane)");
        const double reached = expectedLightsPerPoint(generator, *solved);
        if (reached < density.lights_per_point * (1.0 - 1e-6))
            notes.push_back(range->file() + ": " + range->path() + ": at " +
                            std::to_string(generator.count) + " lights the cones cover at most " +
                            formatNumber(std::round(reached * 100.0) / 100.0) +
                            " lights per point; range " + formatNumber(*solved) + " covers that");
    }
    auto attenuation = node.find("attenuation");
    if (attenuation && attenuation->json().is_object()) {
        GBR_TRY(checkObject(*attenuation, {"relative_to_range"}));
        GBR_TRY_ASSIGN(const Node relative, attenuation->require("relative_to_range"));
        GBR_TRY_ASSIGN(generator.relative_attenuation, readAttenuation(relative));
        if (!generator.range_density && !generator.prototype.range)
            return attenuation->error("relative_to_range needs a range");
    }
    return {};
}

Result<void> readGenerator(const Node& node, Scene& scene) {
    GBR_TRY_ASSIGN(const Node generate, node.require("generate"));
    LightGenerator generator;
    GBR_TRY_ASSIGN(generator.prototype.type, readLightType(generate));
    const LightType type = generator.prototype.type;
    GBR_TRY(rejectKeysOfOtherTypes(node, type, /*is_generator=*/true));
    std::vector<std::string_view> keys = {"generate", "count", "seed", "box", "intensity"};
    for (std::string_view key : shapeKeys(type)) keys.push_back(key);
    GBR_TRY(checkObject(node, keys));

    GBR_TRY_ASSIGN(const Node count, node.require("count"));
    GBR_TRY_ASSIGN(generator.count, readInteger(count, 1, static_cast<long long>(kMaxLights)));
    GBR_TRY(checkLightCount(count, scene.lights.size(), generator.count));
    if (auto seed = node.find("seed")) {
        GBR_TRY_ASSIGN(generator.seed, readSeed(*seed));
    }
    GBR_TRY_ASSIGN(const Node box_node, node.require("box"));
    GBR_TRY_ASSIGN(const Bounds box, readBounds(box_node, Interval{}));
    generator.box_min = box.min;
    generator.box_max = box.max;
    if (auto intensity = node.find("intensity")) {
        if (intensity->json().is_object() && intensity->find("hsv")) {
            GBR_TRY(checkObject(*intensity, {"hsv"}));
            GBR_TRY_ASSIGN(const Node hsv, intensity->require("hsv"));
            GBR_TRY_ASSIGN(const Bounds range, readHsvBounds(hsv));
            generator.hsv = true;
            generator.intensity_min = range.min;
            generator.intensity_max = range.max;
        } else if (intensity->json().is_object()) {
            GBR_TRY_ASSIGN(const Bounds range, readBounds(*intensity, atLeast(0.0)));
            generator.intensity_min = range.min;
            generator.intensity_max = range.max;
        } else {
            GBR_TRY_ASSIGN(generator.intensity_min, readVec3(*intensity, atLeast(0.0)));
            generator.intensity_max = generator.intensity_min;
        }
    }
    GBR_TRY(readShape(node, generator.prototype, /*is_generator=*/true));
    GBR_TRY(readGeneratorRange(node, generator, scene.notes));

    generator.first_light = scene.lights.size();
    generator.count_in_file = generator.count;
    std::vector<Light> lights = generateLights(generator);
    scene.lights.insert(scene.lights.end(), lights.begin(), lights.end());
    scene.generators.push_back(generator);
    scene.notes.push_back(node.file() + ": " + node.path() + ": generated " +
                          std::to_string(generator.count) + " " + typeName(type) +
                          " lights from seed " + std::to_string(generator.seed));
    return {};
}

}  // namespace

void readLights(const Node& node, Scene& scene, ProblemList& problems) {
    if (!problems.check(checkArray(node))) return;
    for (std::size_t i = 0; i < node.json().size(); ++i) {
        const Node light = node.element(i);
        if (!light.json().is_object()) {
            problems.add(light.error("expected an object, got " + describeType(light.json())).error());
            continue;
        }
        const bool is_generator = light.find("generate").has_value();
        if (is_generator && light.find("type")) {
            problems.add(light.error("give either type (one light) or generate (a generator), not both").error());
            continue;
        }
        problems.check(is_generator ? readGenerator(light, scene) : readSingleLight(light, scene));
    }
}

}  // namespace gbr::scene_json
