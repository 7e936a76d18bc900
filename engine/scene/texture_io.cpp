#include "scene/texture_io.h"

#include "image/signatures.h"
#include "image/stb_failure.h"
#include "util/file_read.h"

#include <stb_image.h>

#include <climits>
#include <cstring>
#include <memory>

namespace gbr {
namespace {

struct StbiFree {
    void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

// The formats textures may have (SPEC 2, glTF's image/png and image/jpeg). stb_image reads
// more (HDR, PSD, GIF, TGA, BMP, PNM, PIC), but those decoders are not needed and not
// hardened: its Radiance decoder loops forever on some run lengths (found by fuzzing,
// tests/data/fuzz-regressions/image/radiance-hdr-rle-endless-loop.hdr).
bool isPngOrJpeg(const unsigned char* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    return image_signature::isPng(bytes) || image_signature::isJpeg(bytes);
}

}  // namespace

Result<void> checkTextureHeader(const unsigned char* data, std::size_t size, const std::string& name) {
    if (size == 0) return badInput(name + ": image is empty");
    if (size > std::size_t(INT_MAX)) return badInput(name + ": image data is larger than 2 GiB");
    if (!isPngOrJpeg(data, size))
        return badInput(name + ": cannot decode image (not PNG or JPEG data)");
    // The header before decoding, so an absurd size is refused, not allocated.
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, static_cast<int>(size), &width, &height, &channels))
        return badInput(name + ": cannot decode image (" + stbFailureReason() + ")");
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        return badInput(name + ": image is " + std::to_string(width) + "x" + std::to_string(height) +
                        ", sides must be 1.." + std::to_string(kMaxImageSide));
    return {};
}

Result<Texture> decodeTextureMemory(const unsigned char* data, std::size_t size, std::string name,
                                    bool srgb) {
    if (auto ok = checkTextureHeader(data, size, name); !ok) return std::unexpected(ok.error());
    const int length = static_cast<int>(size);
    int width = 0, height = 0, channels = 0;

    std::unique_ptr<stbi_uc, StbiFree> pixels(
        stbi_load_from_memory(data, length, &width, &height, &channels, 4));
    if (!pixels) return badInput(name + ": cannot decode image (" + stbFailureReason() + ")");

    Texture texture;
    texture.name = std::move(name);
    texture.width = width;
    texture.height = height;
    texture.srgb = srgb;
    const std::size_t bytes = std::size_t(width) * std::size_t(height) * 4;
    texture.rgba8.resize(bytes);
    std::memcpy(texture.rgba8.data(), pixels.get(), bytes);
    return texture;
}

Result<Texture> loadTextureFile(const std::filesystem::path& path, bool srgb) {
    auto bytes = readFileCapped(path, kMaxTextureFileBytes);
    if (!bytes) return std::unexpected(std::move(bytes.error()));
    return decodeTextureMemory(reinterpret_cast<const unsigned char*>(bytes->data()), bytes->size(),
                               path.string(), srgb);
}

}  // namespace gbr
