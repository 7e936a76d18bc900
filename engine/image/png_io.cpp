#include "image/png_io.h"

#include "image/image_limits.h"
#include "image/stb_failure.h"
#include "util/atomic_file.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <climits>
#include <cstdint>
#include <memory>
#include <vector>

namespace gbr {

using image_detail::checkImageSize;

namespace {

// Encodes 8-bit RGB rows (top row first, as PNG stores them) in memory, then writes them
// with the atomic writer, which checks every write, the fsync and the close: stb's own file
// writer ignores short writes (a full disk would leave a truncated PNG and report success).
Result<void> writeRgb8Png(const std::filesystem::path& path, int width, int height,
                          const std::vector<std::uint8_t>& rgb) {
    std::string encoded;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
    };
    if (stbi_write_png_to_func(append, &encoded, width, height, 3, rgb.data(), width * 3) == 0)
        return runtimeError(path.string() + ": cannot encode the PNG data");
    return writeFileAtomically(path, encoded);
}

Result<void> checkPixelCount(const std::filesystem::path& path, std::size_t got, std::size_t expected,
                             const char* what) {
    if (got == expected) return {};
    return badInput(path.string() + ": image holds " + std::to_string(got) + " " + what + ", expected " +
                    std::to_string(expected));
}

}  // namespace

Result<void> writePng(const std::filesystem::path& path, const ImageRGBA& image,
                      const PngEncoding& encoding) {
    if (auto ok = checkImageSize(path, image.width, image.height); !ok) return ok;
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    if (auto ok = checkPixelCount(path, image.pixels.size(), count * 4, "floats"); !ok) return ok;
    std::vector<std::uint8_t> rgb(count * 3);
    for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < 3; ++c)
            rgb[i * 3 + c] = encodeDisplay8(image.pixels[i * 4 + c], encoding);
    return writeRgb8Png(path, image.width, image.height, rgb);
}

Result<void> writePng(const std::filesystem::path& path, const ImageRGBA8& image) {
    if (auto ok = checkImageSize(path, image.width, image.height); !ok) return ok;
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    if (auto ok = checkPixelCount(path, image.pixels.size(), count * 4, "bytes"); !ok) return ok;
    std::vector<std::uint8_t> rgb(count * 3);
    for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = image.pixels[i * 4 + c];
    return writeRgb8Png(path, image.width, image.height, rgb);
}

namespace image_detail {
namespace {

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

// Converts decoded samples of `channels` components (grey, grey+alpha, RGB, RGBA) to linear
// RGBA: colour through the inverse sRGB curve, alpha as stored (PNG alpha is linear).
template <class Sample>
ImageRGBA toLinear(const Sample* samples, int width, int height, int channels, double scale) {
    ImageRGBA image{width, height, std::vector<float>(std::size_t(width) * height * 4)};
    // A table per code value: 256 or 65536 entries instead of a pow per sample.
    std::vector<float> decode(std::size_t(scale) + 1);
    for (std::size_t v = 0; v < decode.size(); ++v)
        decode[v] = float(srgbDecode(double(v) / scale));
    const std::size_t count = std::size_t(width) * height;
    for (std::size_t i = 0; i < count; ++i) {
        const Sample* s = samples + i * std::size_t(channels);
        float* out = &image.pixels[i * 4];
        if (channels <= 2) {
            out[0] = out[1] = out[2] = decode[s[0]];
        } else {
            for (int c = 0; c < 3; ++c) out[c] = decode[s[c]];
        }
        const bool has_alpha = channels == 2 || channels == 4;
        out[3] = has_alpha ? float(double(s[channels - 1]) / scale) : 1.0f;
    }
    return image;
}

}  // namespace

Result<ImageRGBA> decodePng(std::string_view bytes, const std::string& name) {
    // stb takes the length as an int; the readers cap files below 2 GiB.
    if (bytes.size() > std::size_t(INT_MAX))
        return badInput(name + ": PNG data is larger than 2 GiB");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = int(bytes.size());
    int width = 0, height = 0, channels = 0;
    // The header alone first, so an absurd size is refused before anything is allocated.
    if (stbi_info_from_memory(data, length, &width, &height, &channels) == 0)
        return badInput(name + ": not a readable PNG: " + stbFailureReason());
    if (auto ok = checkImageSize(name, width, height); !ok) return std::unexpected(ok.error());
    if (stbi_is_16_bit_from_memory(data, length)) {
        std::unique_ptr<stbi_us, StbFree> pixels(
            stbi_load_16_from_memory(data, length, &width, &height, &channels, 0));
        if (!pixels) return badInput(name + ": corrupt or truncated PNG: " + stbFailureReason());
        return toLinear(pixels.get(), width, height, channels, 65535.0);
    }
    std::unique_ptr<stbi_uc, StbFree> pixels(
        stbi_load_from_memory(data, length, &width, &height, &channels, 0));
    if (!pixels) return badInput(name + ": corrupt or truncated PNG: " + stbFailureReason());
    return toLinear(pixels.get(), width, height, channels, 255.0);
}

}  // namespace image_detail
}  // namespace gbr
