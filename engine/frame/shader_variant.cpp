#include "frame/shader_variant.h"

#include <stdexcept>
#include <string_view>

namespace gbr {

namespace {
constexpr GBufferLayoutKind kLayouts[] = {GBufferLayoutKind::Full, GBufferLayoutKind::Compact};
struct ListVariant {
    unsigned lists;
    unsigned tile;
};
constexpr ListVariant kListVariants[] = {{0, 0}, {1, 16}, {2, 16}};
}  // namespace

std::vector<std::string> ShaderFeatures::defines() const {
    std::vector<std::string> out;
    for (const ShaderFeatureFlag& f : kShaderFeatureFlags)
        if (this->*f.member) out.push_back(f.define);
    return out;
}

std::vector<std::string> ShaderFeatures::preludeDefines() const {
    std::vector<std::string> out = defines();
    for (std::string& d : gbufferLayout(gbuffer).defines()) out.push_back(std::move(d));
    if (tile_size > 0) out.push_back("GBR_TILE_SIZE " + std::to_string(tile_size));
    if (light_lists > 0) out.push_back("GBR_LIGHT_LISTS " + std::to_string(light_lists));
    return out;
}

bool ShaderFeatures::*lightKindFlag(LightType type) {
    const std::string_view name = lightKind(type).name;
    for (const ShaderFeatureFlag& flag : kShaderFeatureFlags)
        if (name == flag.name) return flag.member;
    throw std::logic_error("light kind '" + std::string(name) + "' has no shader feature flag");
}

std::string ShaderFeatures::describe() const {
    std::string out;
    for (const ShaderFeatureFlag& f : kShaderFeatureFlags)
        if (this->*f.member) out += (out.empty() ? "" : " ") + std::string(f.name);
    // The default layout and no tile size stay implicit, so a frame that uses them names
    // only its flags in --explain.
    if (gbuffer != GBufferLayoutKind::Full)
        out += (out.empty() ? "" : " ") + std::string("gbuffer=") + gbufferLayoutName(gbuffer);
    if (tile_size > 0) out += (out.empty() ? "" : " ") + std::string("tile=") + std::to_string(tile_size);
    if (light_lists > 0) out += (out.empty() ? "" : " ") + std::string(light_lists == 1 ? "tiled" : "clustered");
    return out.empty() ? "(none)" : out;
}

std::vector<ShaderFeatures> representativeShaderFeatures() {
    std::vector<ShaderFeatures> flag_sets;
    ShaderFeatures none, all;
    for (const ShaderFeatureFlag& f : kShaderFeatureFlags) all.*f.member = true;
    flag_sets.push_back(none);
    flag_sets.push_back(all);
    for (const ShaderFeatureFlag& f : kShaderFeatureFlags) {
        ShaderFeatures alone = none, all_but = all;
        alone.*f.member = true;
        all_but.*f.member = false;
        flag_sets.push_back(alone);
        flag_sets.push_back(all_but);
    }
    std::vector<ShaderFeatures> out;
    for (GBufferLayoutKind layout : kLayouts)
        for (const ListVariant& v : kListVariants)
            for (ShaderFeatures f : flag_sets) {
                f.gbuffer = layout;
                f.tile_size = v.tile;
                f.light_lists = v.lists;
                out.push_back(f);
            }
    return out;
}

}  // namespace gbr
