// The light kinds of SPEC 4.1 as one table (directional, point, spot): what the scene readers
// accept, which keys a kind takes, how the light list sorts lights into one run per kind (the
// shaders' u_light_ranges, the reference's light_ranges), which shader variant flag a kind
// compiles in, whether culling bounds it, and what --explain and --stats call it all follow
// from a row here. Adding a kind (an area light) is a row, its shading function on both sides
// (shaders/common/shading.glsl, engine/reference/shading.cpp) and its bounds function
// (lighting/light_bounds.cpp); docs/architecture.md lists the places. Plain data.
//
// The GLSL sees the kinds as `const uint GBR_LIGHT_<NAME> = <index>u;`, generated from this
// table (lightKindsGlsl(), included as "generated/light_kinds.glsl"), and the GPU light
// record's stride as GBR_LIGHT_TEXELS.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace gbr {

// The order of the enum is the order of the light list's runs and of kLightKinds.
enum class LightType : std::uint8_t { Directional, Point, Spot };

struct LightKind {
    LightType type;
    const char* name;       // scene files' "type", glTF's KHR_lights_punctual type, reports
    const char* glsl_name;  // GBR_LIGHT_<glsl_name>: the index of its run in u_light_ranges
    bool positioned;  // has a position: a finite reach, culled by the frustum, tiles, volumes
    bool aimed;       // has a direction (of travel)
    bool attenuated;  // D(d) and the range window (attenuation, range)
    bool coned;       // a cone (cutoff_deg, and exponent or inner_deg)
    bool shadows;     // may cast shadows (the `shadow` key, SPEC 4.5)
    // The scene file's default (a, b, c) of D(d) = a + b d + c d^2 (SPEC 4.1).
    double default_attenuation[3];
};

inline constexpr std::size_t kLightKindCount = 3;
inline constexpr std::array<LightKind, kLightKindCount> kLightKinds = {{
    {LightType::Directional, "directional", "DIRECTIONAL", false, true, false, false, true, {1.0, 0.0, 1.0}},
    {LightType::Point, "point", "POINT", true, false, true, false, true, {1.0, 0.0, 1.0}},
    {LightType::Spot, "spot", "SPOT", true, true, true, true, true, {1.0, 0.0, 0.0}},
}};
// u_light_ranges is a uvec4 of run ends: a fourth kind still fits.
static_assert(kLightKindCount <= 4, "u_light_ranges holds at most four runs");

constexpr const LightKind& lightKind(LightType type) { return kLightKinds[std::size_t(type)]; }
constexpr std::size_t kindIndex(LightType type) { return std::size_t(type); }
// The kind named `name` (a scene file's or glTF's "type"); nullptr when there is none.
const LightKind* lightKindNamed(std::string_view name);
// "directional, point or spot": the names for an error message.
std::string lightKindNameList();

// What the GPU light record (lighting/gpu_tables.h GpuLight, shaders/common/scene_data.glsl)
// takes per light, in RGBA32F texels: four for the shading parameters every kind shares, one
// of per-light extras (a shadow-map index, a future kind's shape) so that a new field needs
// no new stride.
inline constexpr int kGpuLightTexels = 5;

// The GLSL text of "generated/light_kinds.glsl": the kind indices, GBR_LIGHT_KIND_COUNT and
// GBR_LIGHT_TEXELS.
std::string lightKindsGlsl();

}  // namespace gbr
