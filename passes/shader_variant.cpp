#include "passes/shader_variant.h"

namespace gbr {

namespace {
struct Flag {
    bool ShaderFeatures::*member;
    const char* define;
    const char* name;
};
constexpr Flag kFlags[] = {
    {&ShaderFeatures::directional, "GBR_HAS_DIRECTIONAL", "directional"},
    {&ShaderFeatures::point, "GBR_HAS_POINT", "point"},
    {&ShaderFeatures::spot, "GBR_HAS_SPOT", "spot"},
    {&ShaderFeatures::specular, "GBR_HAS_SPECULAR", "specular"},
    {&ShaderFeatures::toon, "GBR_HAS_TOON", "toon"},
    {&ShaderFeatures::textures, "GBR_HAS_TEXTURES", "textures"},
    {&ShaderFeatures::normal_maps, "GBR_HAS_NORMAL_MAP", "normal-maps"},
    {&ShaderFeatures::emissive_textures, "GBR_HAS_EMISSIVE_TEXTURE", "emissive-textures"},
    {&ShaderFeatures::write_ids, "GBR_WRITE_IDS", "ids"},
    {&ShaderFeatures::write_terms, "GBR_WRITE_TERMS", "terms"},
};
}  // namespace

std::vector<std::string> ShaderFeatures::defines() const {
    std::vector<std::string> out;
    for (const Flag& f : kFlags)
        if (this->*f.member) out.push_back(f.define);
    return out;
}

std::string ShaderFeatures::describe() const {
    std::string out;
    for (const Flag& f : kFlags)
        if (this->*f.member) out += (out.empty() ? "" : " ") + std::string(f.name);
    return out.empty() ? "(none)" : out;
}

std::vector<ShaderFeatures> allShaderFeatureCombinations() {
    constexpr int kCount = int(std::size(kFlags));
    std::vector<ShaderFeatures> all;
    for (int bits = 0; bits < (1 << kCount); ++bits) {
        ShaderFeatures f;
        for (int i = 0; i < kCount; ++i) f.*kFlags[i].member = (bits >> i) & 1;
        all.push_back(f);
    }
    return all;
}

}  // namespace gbr
