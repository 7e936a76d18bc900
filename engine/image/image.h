// Linear float images and the files they travel in (SPEC 6, 7). No GL.
//
// Rows run top to bottom everywhere: in memory, in PNG and in EXR (SPEC 2). Every writer is
// atomic (util/atomic_file.h): a failed write leaves an existing output untouched. No
// exception escapes: OpenEXR's are caught and returned as errors naming the file.
// Formats, channels and limits are described in docs/image-formats.md.
#pragma once

#include "image/max_image_side.h"
#include "image/tonemap.h"
#include "util/error.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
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

// 8-bit display values (already tonemapped and encoded), RGBA, rows top to bottom: what a
// window shows (gbr view's screenshots).
struct ImageRGBA8 {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4
};

// One named float channel of a multi-channel EXR ("R", "albedo.R", "Z", "object.X", ...).
struct ImageChannel {
    std::string name;
    std::vector<float> values;  // width * height, rows top to bottom
};

struct ChannelImage {
    int width = 0;
    int height = 0;
    std::vector<ImageChannel> channels;
    std::map<std::string, std::string> string_attributes;  // header attributes
    // 16 floats in the memory order of Imath::M44f, which is the column-major order of a
    // glm::mat4 (Imath's row-vector convention keeps the translation in x[3][0..2], where
    // glm's column 3 holds it): pass glm::value_ptr(m) straight in.
    std::map<std::string, std::vector<float>> matrix_attributes;
    const ImageChannel* find(const std::string& name) const;
};

using PngEncoding = ToneMapping;

// What a writer had to change so the file holds only finite values of its pixel type
// (SPEC 4.3: overflow saturates, with one warning printed by the caller).
struct WriteReport {
    std::size_t saturated_values = 0;  // beyond the type's range or +-Inf, stored as +-max
    std::size_t nan_values = 0;        // NaN, stored as 0
    bool clean() const { return saturated_values == 0 && nan_values == 0; }
};

// RGB, 8 bits per channel, tonemapped and sRGB-encoded by encodeDisplay8 (alpha is dropped).
Result<void> writePng(const std::filesystem::path& path, const ImageRGBA& image,
                      const PngEncoding& encoding);
// RGB of already-encoded 8-bit pixels, stored as they are (alpha is dropped).
Result<void> writePng(const std::filesystem::path& path, const ImageRGBA8& image);
// Linear R, G, B, A, FLOAT (or HALF when `half`), ZIP. Values are made finite (see WriteReport).
Result<WriteReport> writeExr(const std::filesystem::path& path, const ImageRGBA& image,
                             bool half);
// Every channel of `image` under its own name, plus its string and matrix attributes; single
// part, ZIP. With `half`, channels are HALF except those that keepsFloatInHalfMode names;
// HALF channels saturate like writeExr, FLOAT channels are written verbatim (the dump's Z
// background is +Inf by contract).
Result<WriteReport> writeExrChannels(const std::filesystem::path& path,
                                     const ChannelImage& image, bool half);
// Channels whose values half cannot hold: Z (+Inf background, depth precision), P.X/Y/Z (world
// positions), and the integers material, object, primitive, lights (exact only to 2048 in half).
bool keepsFloatInHalfMode(const std::string& channel_name);

// How many values sit at +-FLT_MAX: radiance that overflowed float and was saturated by the
// renderer (SPEC 4.3 asks for one warning when that happens).
std::size_t countSaturatedFloats(const std::vector<float>& values);

// Reads PNG (8 or 16 bit, grey or RGB, with or without alpha; colour decoded to linear with
// the inverse sRGB transfer, alpha linear) or EXR (R, G, B, A of the data window; missing A = 1,
// a file with only Y is grey), told apart by their signatures. Refuses sides > kMaxImageSide.
Result<ImageRGBA> readImage(const std::filesystem::path& path);
// Every channel as float, plus the string and M44f (and M44d, narrowed) attributes.
Result<ChannelImage> readExrChannels(const std::filesystem::path& path);

// The same two readers over a file's bytes held in memory; `name` starts every message.
Result<ImageRGBA> readImageFromMemory(std::string_view bytes, const std::string& name);
Result<ChannelImage> readExrChannelsFromMemory(std::string_view bytes, const std::string& name);

}  // namespace gbr
