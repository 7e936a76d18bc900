#include "util/light_kinds.h"

namespace gbr {

// The table's rows are in the enum's order: lightKind() indexes it by the enum.
static_assert([] {
    for (std::size_t i = 0; i < kLightKindCount; ++i)
        if (std::size_t(kLightKinds[i].type) != i) return false;
    return true;
}());

// Kinds without a position (in no culled list) come first: lights [0, LightList::unboundedEnd()).
static_assert([] {
    bool positioned_seen = false;
    for (const LightKind& kind : kLightKinds) {
        if (!kind.positioned && positioned_seen) return false;
        positioned_seen = positioned_seen || kind.positioned;
    }
    return true;
}());

const LightKind* lightKindNamed(std::string_view name) {
    for (const LightKind& kind : kLightKinds)
        if (name == kind.name) return &kind;
    return nullptr;
}

std::string lightKindNameList() {
    std::string out;
    for (std::size_t i = 0; i < kLightKindCount; ++i) {
        if (i > 0) out += i + 1 == kLightKindCount ? " or " : ", ";
        out += kLightKinds[i].name;
    }
    return out;
}

std::string lightKindsGlsl() {
    std::string out = "// Generated from engine/util/light_kinds.h (lightKindsGlsl): edit there.\n";
    for (std::size_t i = 0; i < kLightKindCount; ++i)
        out += "const uint GBR_LIGHT_" + std::string(kLightKinds[i].glsl_name) + " = " + std::to_string(i) + "u;\n";
    out += "const uint GBR_LIGHT_KIND_COUNT = " + std::to_string(kLightKindCount) + "u;\n";
    out += "const int GBR_LIGHT_TEXELS = " + std::to_string(kGpuLightTexels) + ";\n";
    return out;
}

}  // namespace gbr
