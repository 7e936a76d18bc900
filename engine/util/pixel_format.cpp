#include "util/pixel_format.h"

namespace gbr {

const char* pixelFormatName(PixelFormat format) {
    switch (format) {
        case PixelFormat::RGBA32F: return "RGBA32F";
        case PixelFormat::RGBA16F: return "RGBA16F";
        case PixelFormat::RGBA8: return "RGBA8";
        case PixelFormat::RGB10A2: return "RGB10_A2";
        case PixelFormat::RG16: return "RG16";
        case PixelFormat::RG16Snorm: return "RG16_SNORM";
        case PixelFormat::RG32UI: return "RG32UI";
        case PixelFormat::RGBA16UI: return "RGBA16UI";
        case PixelFormat::RGBA8UI: return "RGBA8UI";
        case PixelFormat::R32UI: return "R32UI";
        case PixelFormat::R32F: return "R32F";
        case PixelFormat::Depth32F: return "DEPTH32F";
    }
    return "?";
}

int pixelFormatBytes(PixelFormat format) {
    switch (format) {
        case PixelFormat::RGBA32F: return 16;
        case PixelFormat::RGBA16F: case PixelFormat::RG32UI: case PixelFormat::RGBA16UI: return 8;
        case PixelFormat::RGBA8: case PixelFormat::RGBA8UI: case PixelFormat::RGB10A2: case PixelFormat::RG16:
        case PixelFormat::RG16Snorm: case PixelFormat::R32UI: case PixelFormat::R32F:
        case PixelFormat::Depth32F: return 4;
    }
    return 0;
}

bool isDepthFormat(PixelFormat format) { return format == PixelFormat::Depth32F; }

bool isIntegerFormat(PixelFormat format) {
    return format == PixelFormat::RG32UI || format == PixelFormat::R32UI || format == PixelFormat::RGBA16UI ||
           format == PixelFormat::RGBA8UI;
}

}  // namespace gbr
