#include "scene/gltf_textures.h"

#include "scene/texture_io.h"

#include <array>
#include <cmath>
#include <tuple>

namespace gbr::gltf {
namespace {

constexpr int kNearest = 0x2600, kLinear = 0x2601;
constexpr int kNearestMipNearest = 0x2700, kLinearMipNearest = 0x2701;
constexpr int kNearestMipLinear = 0x2702, kLinearMipLinear = 0x2703;
constexpr int kRepeat = 0x2901, kClampToEdge = 0x812F, kMirroredRepeat = 0x8370;

// glTF sampler enums are GL's; undefined filters get gbr's defaults (linear, trilinear).
Result<Sampler> importSampler(const Context& ctx, int index, const std::string& texture_name) {
    Sampler out;
    if (index < 0) return out;  // glTF: "repeat wrapping and auto filtering"
    if (static_cast<std::size_t>(index) >= ctx.model.samplers.size())
        return std::unexpected(
            ctx.error(texture_name, "sampler " + std::to_string(index) + " does not exist"));
    const auto& s = ctx.model.samplers[static_cast<std::size_t>(index)];
    const std::string name = indexed("samplers", static_cast<std::size_t>(index));
    if (s.magFilter != -1) {
        if (s.magFilter != kNearest && s.magFilter != kLinear)
            return std::unexpected(
                ctx.error(name + ".magFilter", "invalid value " + std::to_string(s.magFilter)));
        out.mag_filter = s.magFilter;
    }
    if (s.minFilter != -1) {
        switch (s.minFilter) {
            case kNearest:
            case kLinear:
            case kNearestMipNearest:
            case kLinearMipNearest:
            case kNearestMipLinear:
            case kLinearMipLinear:
                out.min_filter = s.minFilter;
                break;
            default:
                return std::unexpected(
                    ctx.error(name + ".minFilter", "invalid value " + std::to_string(s.minFilter)));
        }
    }
    for (auto [value, field, target] :
         {std::tuple{s.wrapS, "wrapS", &out.wrap_s}, std::tuple{s.wrapT, "wrapT", &out.wrap_t}}) {
        if (value != kRepeat && value != kClampToEdge && value != kMirroredRepeat)
            return std::unexpected(
                ctx.error(name + "." + field, "invalid value " + std::to_string(value)));
        *target = value;
    }
    return out;
}

// textures[i].source, checked, with a message naming the extension when only an extension
// (KHR_texture_basisu, EXT_texture_webp, ...) gives the image.
Result<int> imageOf(const Context& ctx, int texture) {
    const std::string name = indexed("textures", static_cast<std::size_t>(texture));
    const auto& t = ctx.model.textures[static_cast<std::size_t>(texture)];
    if (t.source < 0) {
        std::string via;
        for (const auto& [ext, value] : t.extensions) via += (via.empty() ? "" : ", ") + ext;
        return std::unexpected(ctx.error(name, via.empty() ? "has no source image"
                                                           : "its image comes only through " + via +
                                                                 ", which gbr does not support"));
    }
    if (static_cast<std::size_t>(t.source) >= ctx.model.images.size())
        return std::unexpected(
            ctx.error(name, "source image " + std::to_string(t.source) + " does not exist"));
    return t.source;
}

Result<Texture> decodeImage(const Context& ctx, int index, bool srgb) {
    const auto& image = ctx.model.images[static_cast<std::size_t>(index)];
    const std::string element = indexed("images", static_cast<std::size_t>(index));
    if (image.image.empty())
        // tinygltf reports success for an external image it could not read (PLATFORM.md).
        return std::unexpected(
            ctx.error(element, "image file '" + image.uri + "' is missing or unreadable"));
    auto texture = decodeTextureMemory(image.image.data(), image.image.size(),
                                       ctx.file + ": " + element, srgb);
    if (!texture) return std::unexpected(texture.error());
    texture->name = ctx.name + ": " + element +
                    (image.uri.empty() || image.uri.starts_with("data:") ? std::string()
                                                                         : " (" + image.uri + ")");
    return texture;
}

Result<int> checkSlot(const Context& ctx, const TextureSlot& slot, const std::string& where) {
    if (slot.index < 0 || static_cast<std::size_t>(slot.index) >= ctx.model.textures.size())
        return std::unexpected(ctx.error(
            where, "texture " + std::to_string(slot.index) + " does not exist (the file has " +
                       std::to_string(ctx.model.textures.size()) + " textures)"));
    return slot.index;
}

double number(const tinygltf::Value& v, double fallback) {
    return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

// KHR_texture_transform on a texture slot: offset, rotation, scale, texCoord override.
Result<void> applyTransform(const Context& ctx, const TextureSlot& slot, const std::string& where,
                            TextureRef& ref) {
    if (!slot.extensions) return {};
    const auto it = slot.extensions->find("KHR_texture_transform");
    if (it == slot.extensions->end()) return {};
    const tinygltf::Value& t = it->second;
    const std::string element = where + ".extensions.KHR_texture_transform";
    const auto vec2 = [&](const char* key, glm::dvec2 fallback) -> Result<glm::dvec2> {
        if (!t.Has(key)) return fallback;
        const auto& v = t.Get(key);
        if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber())
            return std::unexpected(ctx.error(element + "." + key, "must be 2 numbers"));
        return glm::dvec2(v.Get(0).GetNumberAsDouble(), v.Get(1).GetNumberAsDouble());
    };
    auto offset = vec2("offset", glm::dvec2(0.0));
    if (!offset) return std::unexpected(offset.error());
    auto scale = vec2("scale", glm::dvec2(1.0));
    if (!scale) return std::unexpected(scale.error());
    const double rotation = t.Has("rotation") ? number(t.Get("rotation"), 0.0) : 0.0;
    if (!std::isfinite(rotation) || !std::isfinite(offset->x) || !std::isfinite(offset->y) ||
        !std::isfinite(scale->x) || !std::isfinite(scale->y))
        return std::unexpected(ctx.error(element, "offset, rotation and scale must be finite"));
    ref.uv_offset = *offset;
    ref.uv_rotation = rotation;
    ref.uv_scale = *scale;
    if (t.Has("texCoord")) ref.texcoord = static_cast<int>(number(t.Get("texCoord"), ref.texcoord));
    return {};
}

}  // namespace

Result<TextureRef> importTexture(Context& ctx, const TextureSlot& slot, bool srgb,
                                 const std::string& where) {
    auto texture = checkSlot(ctx, slot, where);
    if (!texture) return std::unexpected(texture.error());
    TextureRef ref;
    ref.texcoord = slot.texcoord;
    if (auto r = applyTransform(ctx, slot, where, ref); !r) return std::unexpected(r.error());
    if (ref.texcoord < 0 || ref.texcoord > 1) {
        ctx.warn(where, "texCoord " + std::to_string(ref.texcoord) +
                            " is not supported (only TEXCOORD_0 and TEXCOORD_1); using TEXCOORD_0");
        ref.texcoord = 0;
    }

    const auto key = std::pair{*texture, srgb};
    if (const auto it = ctx.textures.find(key); it != ctx.textures.end()) {
        ref.texture = it->second;
        return ref;
    }
    auto image = imageOf(ctx, *texture);
    if (!image) return std::unexpected(image.error());
    auto decoded = decodeImage(ctx, *image, srgb);
    if (!decoded) return std::unexpected(decoded.error());
    auto sampler =
        importSampler(ctx, ctx.model.textures[static_cast<std::size_t>(*texture)].sampler,
                      indexed("textures", static_cast<std::size_t>(*texture)));
    if (!sampler) return std::unexpected(sampler.error());
    decoded->sampler = *sampler;
    ref.texture = static_cast<int>(ctx.scene.textures.size());
    ctx.scene.textures.push_back(std::move(*decoded));
    ctx.textures.emplace(key, ref.texture);
    return ref;
}

Result<glm::dvec2> meanMetallicRoughness(Context& ctx, const TextureSlot& slot,
                                         const std::string& where) {
    auto texture = checkSlot(ctx, slot, where);
    if (!texture) return std::unexpected(texture.error());
    auto image = imageOf(ctx, *texture);
    if (!image) return std::unexpected(image.error());
    auto decoded = decodeImage(ctx, *image, false);
    if (!decoded) return std::unexpected(decoded.error());
    double metallic = 0.0, roughness = 0.0;
    const std::size_t pixels = decoded->rgba8.size() / 4;
    for (std::size_t i = 0; i < pixels; ++i) {
        roughness += decoded->rgba8[i * 4 + 1];
        metallic += decoded->rgba8[i * 4 + 2];
    }
    const double n = 255.0 * static_cast<double>(pixels);
    return glm::dvec2(metallic / n, roughness / n);
}

glm::dvec3 meanLinearColor(const Texture& texture) {
    std::array<double, 256> to_linear{};
    for (int i = 0; i < 256; ++i) {
        const double c = i / 255.0;
        to_linear[static_cast<std::size_t>(i)] = !texture.srgb ? c
                                                 : c <= 0.04045
                                                     ? c / 12.92
                                                     : std::pow((c + 0.055) / 1.055, 2.4);
    }
    glm::dvec3 sum(0.0);
    const std::size_t pixels = texture.rgba8.size() / 4;
    for (std::size_t i = 0; i < pixels; ++i)
        for (int c = 0; c < 3; ++c)
            sum[c] += to_linear[texture.rgba8[i * 4 + static_cast<std::size_t>(c)]];
    return pixels ? sum / static_cast<double>(pixels) : glm::dvec3(1.0);
}

}  // namespace gbr::gltf
