#include "scene/gltf_materials.h"

#include "scene/gltf_textures.h"

#include <algorithm>
#include <cmath>

namespace gbr::gltf {
namespace {

constexpr double kDielectricF0 = 0.04;  // glTF's fixed reflectance of non-metals
constexpr double kAmbient = 0.1;        // the scene-file default, so both kinds of scene agree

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

PhongTerms phongFromMetallicRoughness(const glm::dvec3& base_color, double metallic,
                                      double roughness) {
    const glm::dvec3 base = glm::clamp(base_color, 0.0, 1.0);
    const double m = std::clamp(metallic, 0.0, 1.0);
    const double r = std::clamp(roughness, 0.0, 1.0);
    PhongTerms t;
    // Reflectance at normal incidence, split into magnitude (k_specular) and tint (colour).
    const glm::dvec3 f0 = glm::mix(glm::dvec3(kDielectricF0), base, m);
    const double e = std::max({f0.r, f0.g, f0.b});
    t.specular_color = e > 0.0 ? glm::clamp(f0 / e, 0.0, 1.0) : glm::dvec3(1.0);
    // Blinn-Phong exponent matching a Beckmann/GGX lobe of alpha = r^2, divided by 4 because
    // gbr's lobe is Phong (reflect(l, n) . v): the angle to the mirror direction is about
    // twice the half-vector angle.
    const double alpha = std::max(r * r, 1e-3);
    t.shininess = std::clamp((2.0 / (alpha * alpha) - 2.0) / 4.0, 1.0, 1024.0);
    // A Phong lobe k_s (r.v)^n reflects k_s * 2 / (n + 2) of the incident light (with k = 1
    // meaning a white Lambertian surface), so it carries the energy e when k_s = e (n + 2) / 2.
    // Smooth surfaces would need k_s > 1: cap it, leaving dielectrics at least 2/3 of the
    // budget for their diffuse term and giving metals all of it.
    t.k_ambient = kAmbient;
    const double cap = (1.0 - kAmbient) * (1.0 / 3.0 + (2.0 / 3.0) * m);
    t.k_specular = std::min(e * (t.shininess + 2.0) / 2.0, cap);
    // Metals have no diffuse term; the rest of the budget is the dielectric's diffuse.
    t.k_diffuse = (1.0 - m) * (1.0 - t.k_ambient - t.k_specular);
    return t;
}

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
    if (pbr.metallicRoughnessTexture.index >= 0) {
        // One Phong term set per material: the texture's mean stands in for its pixels.
        auto mean =
            meanMetallicRoughness(ctx, slotOf(pbr.metallicRoughnessTexture),
                                  element + ".pbrMetallicRoughness.metallicRoughnessTexture");
        if (!mean) return std::unexpected(mean.error());
        mat.metallic *= mean->x;
        mat.roughness *= mean->y;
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
    glm::dvec3 metal_color = mat.color;
    if (mat.base_texture.valid() && mat.metallic > 0.0)
        metal_color *=
            meanLinearColor(ctx.scene.textures[static_cast<std::size_t>(mat.base_texture.texture)]);
    const PhongTerms terms = phongFromMetallicRoughness(metal_color, mat.metallic, mat.roughness);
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
