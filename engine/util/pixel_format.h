// The texture formats the frame's targets use, named without GL so that plans, layouts and
// budgets can be computed and tested without a context. engine/gl maps them to GLenums.
#pragma once

#include <cstdint>

namespace gbr {

enum class PixelFormat : std::uint8_t {
    RGBA32F,
    RGBA16F,
    RGBA8,
    RGB10A2,
    RG16,
    RG16Snorm,
    RG32UI,
    RGBA16UI,
    RGBA8UI,
    R32UI,
    R32F,
    Depth32F,
};

const char* pixelFormatName(PixelFormat format);  // "RGBA32F", for --explain and stats
int pixelFormatBytes(PixelFormat format);         // bytes per pixel
bool isDepthFormat(PixelFormat format);
bool isIntegerFormat(PixelFormat format);  // read and cleared as unsigned integers

}  // namespace gbr
