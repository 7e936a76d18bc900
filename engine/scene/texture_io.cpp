#include "scene/texture_io.h"

#include "scene/file_read.h"

#include <stb_image.h>

#include <climits>
#include <cstring>
#include <memory>

namespace gbr {
namespace {

struct StbiFree {
    void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

std::string failureReason() {
    const char* reason = stbi_failure_reason();
    return reason ? reason : "unknown reason";
}

}  // namespace

Result<Texture> decodeTextureMemory(const unsigned char* data, std::size_t size, std::string name,
                                    bool srgb) {
    if (size == 0) return badInput(name + ": image is empty");
    if (size > std::size_t(INT_MAX)) return badInput(name + ": image data is larger than 2 GiB");
    const int length = static_cast<int>(size);

    // Check the header before decoding, so an absurd size is refused, not allocated.
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, length, &width, &height, &channels))
        return badInput(name + ": cannot decode image (" + failureReason() + ")");
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        return badInput(name + ": image is " + std::to_string(width) + "x" + std::to_string(height) +
                        ", sides must be 1.." + std::to_string(kMaxImageSide));

    std::unique_ptr<stbi_uc, StbiFree> pixels(
        stbi_load_from_memory(data, length, &width, &height, &channels, 4));
    if (!pixels) return badInput(name + ": cannot decode image (" + failureReason() + ")");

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
