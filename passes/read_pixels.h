// Reading GL images to the CPU, top-down (GL rows are bottom-up; every gbr output is
// top-down): into one frame-sized buffer whose rows are then swapped in place. A second
// buffer and a flipped copy cost more than the read itself, mostly in page faults of fresh
// memory (docs/benchmarks.md, "The readback").
#pragma once

#include "gl/gl.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gbr {

// Turns `height` rows of `row` elements each upside down.
template <class T>
void flipRowsInPlace(std::vector<T>& pixels, std::size_t row, int height) {
    for (int y = 0; y < height / 2; ++y)
        std::swap_ranges(pixels.begin() + std::ptrdiff_t(std::size_t(y) * row),
                         pixels.begin() + std::ptrdiff_t(std::size_t(y + 1) * row),
                         pixels.begin() + std::ptrdiff_t(std::size_t(height - 1 - y) * row));
}

// The bound read framebuffer's colour as 8-bit RGBA (what a PNG or a window holds), top-down.
inline std::vector<std::uint8_t> readFramebufferRgba8TopDown(int width, int height) {
    const std::size_t row = std::size_t(width) * 4;
    std::vector<std::uint8_t> pixels(row * std::size_t(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    flipRowsInPlace(pixels, row, height);
    return pixels;
}

}  // namespace gbr
