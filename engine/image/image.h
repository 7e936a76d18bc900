// Linear float images and the files they travel in (SPEC 6). No GL.
#pragma once

#include "scene/scene.h"
#include "util/error.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gbr {

// Linear RGBA float pixels, rows top to bottom (SPEC 2: every output file is top-down).
struct ImageRGBA {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;  // width * height * 4
    float* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * 4]; }
    const float* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * 4]; }
};

// One named float channel of a multi-channel EXR ("R", "albedo.R", "Z", "object", ...).
struct ImageChannel {
    std::string name;
    std::vector<float> values;  // width * height, rows top to bottom
};

struct ChannelImage {
    int width = 0;
    int height = 0;
    std::vector<ImageChannel> channels;
    std::map<std::string, std::string> string_attributes;  // header attributes
    std::map<std::string, std::vector<float>> matrix_attributes;  // 16 floats, column-major
    const ImageChannel* find(const std::string& name) const;
};

struct PngEncoding {
    Tonemap tonemap = Tonemap::Clamp;
    double exposure = 1.0;
};

// Writes atomically: a temporary file in the same folder, renamed into place when complete.
Result<void> writePng(const std::filesystem::path& path, const ImageRGBA& image,
                      const PngEncoding& encoding);
Result<void> writeExr(const std::filesystem::path& path, const ImageRGBA& image, bool half);
Result<void> writeExrChannels(const std::filesystem::path& path, const ChannelImage& image,
                              bool half);

// Reads PNG (decoded to linear with the inverse sRGB transfer) or EXR (R,G,B,A; missing A = 1).
Result<ImageRGBA> readImage(const std::filesystem::path& path);
Result<ChannelImage> readExrChannels(const std::filesystem::path& path);

}  // namespace gbr
