#include "reference/texture_sampling.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace gbr::reference {

namespace {

constexpr int kGlRepeat = 0x2901;
constexpr int kGlClampToEdge = 0x812F;
constexpr int kGlMirroredRepeat = 0x8370;

// Decoding per texel fetch would cost four pow() per channel; the 256 possible values are
// decoded once instead.
const std::array<double, 256>& srgbTable() {
    static const std::array<double, 256> table = [] {
        std::array<double, 256> t{};
        for (int k = 0; k < 256; ++k) t[k] = srgbToLinear(k / 255.0);
        return t;
    }();
    return table;
}

glm::dvec4 texel(const Texture& texture, int x, int y) {
    const std::uint8_t* p = &texture.rgba8[(std::size_t(y) * texture.width + x) * 4];
    if (texture.srgb) {
        const auto& decode = srgbTable();
        return {decode[p[0]], decode[p[1]], decode[p[2]], p[3] / 255.0};
    }
    return {p[0] / 255.0, p[1] / 255.0, p[2] / 255.0, p[3] / 255.0};
}

}  // namespace

double srgbToLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

int wrapTexel(double i, int size, int wrap_mode) {
    const double n = size;
    switch (wrap_mode) {
    case kGlClampToEdge:
        return int(std::clamp(i, 0.0, n - 1.0));
    case kGlMirroredRepeat: {
        // (size - 1) - mirror((i mod 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a)
        double m = std::fmod(i, 2.0 * n);
        if (m < 0.0) m += 2.0 * n;
        const double a = m - n;
        const double mirrored = a >= 0.0 ? a : -(1.0 + a);
        return int((n - 1.0) - mirrored);
    }
    case kGlRepeat:
    default: {
        double m = std::fmod(i, n);
        if (m < 0.0) m += n;
        return int(m);
    }
    }
}

glm::dvec4 sampleBilinear(const Texture& texture, glm::dvec2 uv) {
    double x = uv.x * texture.width - 0.5;
    double y = uv.y * texture.height - 0.5;
    // Checked after scaling: a huge finite uv can overflow to inf here.
    if (!std::isfinite(x)) x = -0.5;
    if (!std::isfinite(y)) y = -0.5;
    const double x0 = std::floor(x);
    const double y0 = std::floor(y);
    const double fx = x - x0;
    const double fy = y - y0;
    const int s = texture.sampler.wrap_s;
    const int t = texture.sampler.wrap_t;
    const int i0 = wrapTexel(x0, texture.width, s);
    const int i1 = wrapTexel(x0 + 1.0, texture.width, s);
    const int j0 = wrapTexel(y0, texture.height, t);
    const int j1 = wrapTexel(y0 + 1.0, texture.height, t);
    const glm::dvec4 top = texel(texture, i0, j0) * (1.0 - fx) + texel(texture, i1, j0) * fx;
    const glm::dvec4 bottom = texel(texture, i0, j1) * (1.0 - fx) + texel(texture, i1, j1) * fx;
    return top * (1.0 - fy) + bottom * fy;
}

}  // namespace gbr::reference
