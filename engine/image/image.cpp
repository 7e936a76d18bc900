#include "image/image.h"

#include "image/channel_names.h"
#include "image/image_limits.h"

#include <array>
#include <limits>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>

namespace gbr {

const ImageChannel* ChannelImage::find(const std::string& name) const {
    for (const ImageChannel& channel : channels)
        if (channel.name == name) return &channel;
    return nullptr;
}

bool keepsFloatInHalfMode(const std::string& channel_name) {
    static constexpr std::array<std::string_view, 8> kFloatOnly = {
        "Z", "P.X", "P.Y", "P.Z", kMaterialChannel, kObjectChannel, kPrimitiveChannel, kLightsChannel};
    for (std::string_view name : kFloatOnly)
        if (channel_name == name) return true;
    return false;
}

namespace image_detail {

std::string sizeText(std::int64_t width, std::int64_t height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

Result<void> checkReadableFile(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return badInput(path.string() + ": cannot open: is a folder, not an image file");
    std::ifstream in(path, std::ios::binary);
    if (!in) return badInput(path.string() + ": cannot open: " + std::strerror(errno));
    return {};
}

Result<void> checkImageSize(const std::filesystem::path& path, std::int64_t width,
                            std::int64_t height) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        return badInput(path.string() + ": image size " + sizeText(width, height) +
                        " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
    return {};
}

}  // namespace image_detail
std::size_t countSaturatedFloats(const std::vector<float>& values) {
    constexpr float kMax = std::numeric_limits<float>::max();
    std::size_t n = 0;
    for (float v : values) n += (v >= kMax || v <= -kMax) ? 1 : 0;
    return n;
}

}  // namespace gbr
