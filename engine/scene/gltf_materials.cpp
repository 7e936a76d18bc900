#include "scene/gltf_materials.h"

#include "scene/gltf_textures.h"

#include <algorithm>
#include <cmath>

namespace gbr::gltf {
namespace {

// Colour factors must lie in [0,1] (glTF 2.0 and SPEC 2); clamp with a warning, but NaN/Inf is
// an error since no clamp makes it meaningful.
Result<glm::dvec4> colorFactor(const Context& ctx, const std::vector<double>& v, std::size_t n,
                               glm::dvec4 fallback, const std::string& element) {
    if (v.empty()) return fallback;
    if (v.size() != n)
        return std::unexpected(ctx.error(element, "must have " + std::to_string(n) +
                                                      " numbers, has " + std::to_string(v.size())));
    glm::dvec4 out = fallback;
    bool clamped = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(v[i])) return std::unexpected(ctx.error(element, "is not finite"));
        const double c = std::clamp(v[i], 0.0, 1.0);
        clamped |= c != v[i];
        out[static_cast<int>(i)] = c;
    }
    if (clamped) ctx.warn(element, "clamped to [0, 1]");
    return out;
}

Result<double> unitFactor(const Context& ctx, double v, const std::string& element) {
    if (!std::isfinite(v)) return std::unexpected(ctx.error(element, "is not finite"));
    if (v < 0.0 || v > 1.0) ctx.warn(element, num(v) + " clamped to [0, 1]");
    return std::clamp(v, 0.0, 1.0);
}

}  // namespace

std::optional<int> normalMapTexcoord(const Context& ctx, int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= ctx.model.materials.size())
        return std::nullopt;
    const auto& nt = ctx.model.materials[static_cast<std::size_t>(index)].normalTexture;
    if (nt.index < 0) return std::nullopt;
    int texcoord = nt.texCoord;
    if (const auto it = nt.extensions.find("KHR_texture_transform");
        it != nt.extensions.end() && it->second.Has("texCoord") &&
        it->second.Get("texCoord").IsNumber())
        texcoord = it->second.Get("texCoord").GetNumberAsInt();
    return texcoord == 1 ? 1 : 0;
}

Result<int> importMaterial(Context& ctx, int index) {
    if (index < 0) return 0;
    if (static_cast<std::size_t>(index) >= ctx.model.materials.size())
        return std::unexpected(ctx.error(indexed("materials", static_cast<std::size_t>(index)),
                                         "does not exist (the file has " +
                                             std::to_string(ctx.model.materials.size()) +
                                             " materials)"));
    if (const auto it = ctx.materials.find(index); it != ctx.materials.end()) return it->second;

    const auto& g = ctx.model.materials[static_cast<std::size_t>(index)];
    const auto& pbr = g.pbrMetallicRoughness;
    const std::string element = indexed("materials", static_cast<std::size_t>(index));
    Material mat;
    mat.name = ctx.name + ": " + element + (g.name.empty() ? "" : " (" + g.name + ")");

    auto base = colorFactor(ctx, pbr.baseColorFactor, 4, glm::dvec4(1.0),
                            element + ".pbrMetallicRoughness.baseColorFactor");
    if (!base) return std::unexpected(base.error());
    auto metallic =
        unitFactor(ctx, pbr.metallicFactor, element + ".pbrMetallicRoughness.metallicFactor");
    if (!metallic) return std::unexpected(metallic.error());
    auto roughness =
        unitFactor(ctx, pbr.roughnessFactor, element + ".pbrMetallicRoughness.roughnessFactor");
    if (!roughness) return std::unexpected(roughness.error());
    mat.metallic = *metallic;
    mat.roughness = *roughness;
    // The material's own Phong terms (below) take the texture's mean for its texels; the
    // renderers sample it per pixel and apply the same rule there (docs/gltf.md).
    glm::dvec2 mean_metallic_roughness(1.0);
    if (pbr.metallicRoughnessTexture.index >= 0) {
        const std::string where = element + ".pbrMetallicRoughness.metallicRoughnessTexture";
        auto mean = meanMetallicRoughness(ctx, slotOf(pbr.metallicRoughnessTexture), where);
        if (!mean) return std::unexpected(mean.error());
        mean_metallic_roughness = *mean;
        auto ref = importTexture(ctx, slotOf(pbr.metallicRoughnessTexture), false, where);
        if (!ref) return std::unexpected(ref.error());
        mat.metallic_roughness_texture = *ref;
    }
    mat.color = glm::dvec3(*base);

    if (pbr.baseColorTexture.index >= 0) {
        auto ref = importTexture(ctx, slotOf(pbr.baseColorTexture), true,
                                 element + ".pbrMetallicRoughness.baseColorTexture");
        if (!ref) return std::unexpected(ref.error());
        mat.base_texture = *ref;
    }
    // A metal's specular colour is its base colour, but k_specular and specular_color are per
    // material: the base texture's mean colour stands in for its texels there.
    const double mean_metallic = mat.metallic * mean_metallic_roughness.x;
    glm::dvec3 metal_color = mat.color;
    if (mat.base_texture.valid() && mean_metallic > 0.0)
        metal_color *=
            meanLinearColor(ctx.scene.textures[static_cast<std::size_t>(mat.base_texture.texture)]);
    const PhongTerms terms = phongFromMetallicRoughness(metal_color, mean_metallic,
                                                        mat.roughness * mean_metallic_roughness.y);
    mat.specular_color = terms.specular_color;
    mat.k_ambient = terms.k_ambient;
    mat.k_diffuse = terms.k_diffuse;
    mat.k_specular = terms.k_specular;
    mat.shininess = terms.shininess;

    if (g.alphaMode.empty() || g.alphaMode == "OPAQUE") {
        mat.alpha_mode = AlphaMode::Opaque;  // glTF: alpha is ignored
        mat.opacity = 1.0;
    } else if (g.alphaMode == "BLEND") {
        mat.alpha_mode = AlphaMode::Blend;
        mat.opacity = base->a;
    } else if (g.alphaMode == "MASK") {
        if (!std::isfinite(g.alphaCutoff) || g.alphaCutoff < 0.0)
            return std::unexpected(ctx.error(element + ".alphaCutoff",
                                             "must be a number >= 0, is " + num(g.alphaCutoff)));
        // alpha_factor * texture alpha >= cutoff  <=>  texture alpha >= cutoff / alpha_factor:
        // the factor moves into the cutoff so that opacity stays 1 (opacity < 1 would send the
        // material to the blended pass). A factor of 0 passes only a cutoff of 0.
        mat.alpha_mode = AlphaMode::Mask;
        mat.opacity = 1.0;
        mat.alpha_cutoff =
            base->a > 0.0 ? g.alphaCutoff / base->a : (g.alphaCutoff > 0.0 ? 2.0 : 0.0);
    } else {
        return std::unexpected(ctx.error(element + ".alphaMode",
                                         "'" + g.alphaMode + "' is not OPAQUE, MASK or BLEND"));
    }
    mat.double_sided = g.doubleSided;

    auto emissive =
        colorFactor(ctx, g.emissiveFactor, 3, glm::dvec4(0.0), element + ".emissiveFactor");
    if (!emissive) return std::unexpected(emissive.error());
    double strength = 1.0;
    if (const auto it = g.extensions.find("KHR_materials_emissive_strength");
        it != g.extensions.end() && it->second.Has("emissiveStrength")) {
        const auto& value = it->second.Get("emissiveStrength");
        strength = value.IsNumber() ? value.GetNumberAsDouble() : -1.0;
        if (!std::isfinite(strength) || strength < 0.0)
            return std::unexpected(
                ctx.error(element + ".extensions.KHR_materials_emissive_strength.emissiveStrength",
                          "must be a finite number >= 0"));
    }
    mat.emission = glm::dvec3(*emissive) * strength;

    if (g.emissiveTexture.index >= 0) {
        auto ref =
            importTexture(ctx, slotOf(g.emissiveTexture), true, element + ".emissiveTexture");
        if (!ref) return std::unexpected(ref.error());
        mat.emissive_texture = *ref;
    }
    if (g.normalTexture.index >= 0) {
        auto ref = importTexture(ctx, slotOf(g.normalTexture), false, element + ".normalTexture");
        if (!ref) return std::unexpected(ref.error());
        mat.normal_texture = *ref;
        if (!std::isfinite(g.normalTexture.scale))
            return std::unexpected(ctx.error(element + ".normalTexture.scale", "is not finite"));
        mat.normal_scale = g.normalTexture.scale;
    }
    if (g.occlusionTexture.index >= 0)
        ctx.note(element + ": occlusionTexture ignored (gbr has no ambient occlusion input)");

    const int out = static_cast<int>(ctx.scene.materials.size());
    ctx.scene.materials.push_back(std::move(mat));
    ctx.materials.emplace(index, out);
    return out;
}

}  // namespace gbr::gltf
