// EXR writing: the beauty image (writeExr) and the multi-channel dump (writeExrChannels) share
// one writer that takes planar channels, each stored as FLOAT or HALF.
#include "image/image.h"

#include "image/image_limits.h"
#include "util/atomic_file.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <set>
#include <variant>

namespace gbr {
namespace {

using image_detail::checkImageSize;

constexpr float kHalfMax = 65504.0f;

// One channel on its way to the file: its samples already converted to the stored type.
struct StoredChannel {
    std::string name;
    std::variant<std::vector<float>, std::vector<Imath::half>> samples;
};

// Makes a value finite for a type whose largest finite value is `max`, counting the changes.
float sanitize(float v, float max, WriteReport& report) {
    if (std::isnan(v)) {
        ++report.nan_values;
        return 0.0f;
    }
    if (v > max || v < -max) {
        ++report.saturated_values;
        return v > 0 ? max : -max;
    }
    return v;
}

// Reads `count` samples from `source` every `stride` floats into the stored type. FLOAT
// channels are sanitized only when asked (the dump keeps its +Inf depth background).
StoredChannel storeChannel(std::string name, const float* source, std::size_t stride,
                           std::size_t count, bool as_half, bool sanitize_float,
                           WriteReport& report) {
    if (as_half) {
        std::vector<Imath::half> out(count);
        for (std::size_t i = 0; i < count; ++i)
            out[i] = Imath::half(sanitize(source[i * stride], kHalfMax, report));
        return {std::move(name), std::move(out)};
    }
    std::vector<float> out(count);
    constexpr float kFloatMax = std::numeric_limits<float>::max();
    for (std::size_t i = 0; i < count; ++i)
        out[i] = sanitize_float ? sanitize(source[i * stride], kFloatMax, report)
                                : source[i * stride];
    return {std::move(name), std::move(out)};
}

struct ExrAttributes {
    const std::map<std::string, std::string>* strings = nullptr;
    const std::map<std::string, std::vector<float>>* matrices = nullptr;
};

void writeExrFile(const std::filesystem::path& file, int width, int height,
                  const std::vector<StoredChannel>& channels, const ExrAttributes& attributes) {
    Imf::Header header(width, height);  // data window = display window, rows top to bottom
    header.compression() = Imf::ZIP_COMPRESSION;
    header.lineOrder() = Imf::INCREASING_Y;
    if (attributes.strings)
        for (const auto& [key, value] : *attributes.strings)
            header.insert(key, Imf::StringAttribute(value));
    if (attributes.matrices)
        for (const auto& [key, m] : *attributes.matrices) {
            Imath::M44f matrix;
            std::memcpy(&matrix.x[0][0], m.data(), 16 * sizeof(float));
            header.insert(key, Imf::M44fAttribute(matrix));
        }
    Imf::FrameBuffer frame;
    for (const StoredChannel& channel : channels) {
        const bool is_half = std::holds_alternative<std::vector<Imath::half>>(channel.samples);
        const Imf::PixelType type = is_half ? Imf::HALF : Imf::FLOAT;
        const std::size_t size = is_half ? sizeof(Imath::half) : sizeof(float);
        // Slice wants a char* even for output, which it only reads.
        char* base = static_cast<char*>(const_cast<void*>(
            std::visit([](const auto& v) -> const void* { return v.data(); }, channel.samples)));
        header.channels().insert(channel.name, Imf::Channel(type));
        frame.insert(channel.name, Imf::Slice(type, base, size, size * std::size_t(width)));
    }
    Imf::OutputFile out(file.c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(height);
}

Result<void> writeAtomically(const std::filesystem::path& path, int width, int height,
                             const std::vector<StoredChannel>& channels,
                             const ExrAttributes& attributes) {
    return writeFileAtomically(path, [&](const std::filesystem::path& temp) -> Result<void> {
        try {
            writeExrFile(temp, width, height, channels, attributes);
        } catch (const std::exception& e) {
            return runtimeError(path.string() + ": cannot write the EXR: " + e.what());
        }
        return {};
    });
}

}  // namespace

Result<WriteReport> writeExr(const std::filesystem::path& path, const ImageRGBA& image,
                             bool half_float) {
    if (auto ok = checkImageSize(path, image.width, image.height); !ok)
        return std::unexpected(ok.error());
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    if (image.pixels.size() != count * 4)
        return badInput(path.string() + ": image holds " + std::to_string(image.pixels.size()) +
                        " floats, expected " + std::to_string(count * 4));
    WriteReport report;
    std::vector<StoredChannel> channels;
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
        channels.push_back(storeChannel(names[c], image.pixels.data() + c, 4, count, half_float,
                                        /*sanitize_float=*/true, report));
    if (auto ok = writeAtomically(path, image.width, image.height, channels, {}); !ok)
        return std::unexpected(ok.error());
    return report;
}

Result<WriteReport> writeExrChannels(const std::filesystem::path& path,
                                     const ChannelImage& image, bool half_float) {
    const std::string name = path.string();
    if (auto ok = checkImageSize(path, image.width, image.height); !ok)
        return std::unexpected(ok.error());
    if (image.channels.empty()) return badInput(name + ": no channels to write");
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    std::set<std::string> seen;
    for (const ImageChannel& channel : image.channels) {
        if (channel.name.empty()) return badInput(name + ": a channel has an empty name");
        if (!seen.insert(channel.name).second)
            return badInput(name + ": channel " + channel.name + " is given twice");
        if (channel.values.size() != count)
            return badInput(name + ": channel " + channel.name + " holds " +
                            std::to_string(channel.values.size()) + " values, expected " +
                            std::to_string(count));
    }
    for (const auto& [key, m] : image.matrix_attributes)
        if (m.size() != 16)
            return badInput(name + ": matrix attribute " + key + " has " +
                            std::to_string(m.size()) + " values, expected 16");
    WriteReport report;
    std::vector<StoredChannel> channels;
    for (const ImageChannel& channel : image.channels) {
        const bool as_half = half_float && !keepsFloatInHalfMode(channel.name);
        channels.push_back(storeChannel(channel.name, channel.values.data(), 1, count, as_half,
                                        /*sanitize_float=*/false, report));
    }
    ExrAttributes attributes{&image.string_attributes, &image.matrix_attributes};
    if (auto ok = writeAtomically(path, image.width, image.height, channels, attributes); !ok)
        return std::unexpected(ok.error());
    return report;
}

}  // namespace gbr
