#include "image/tonemap.h"

#include "image/image.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gbr {

double applyTonemapOperator(double x, Tonemap tonemap) {
    // `!(x > 0)` also catches NaN; reinhard and aces would give NaN for +Inf (inf / inf).
    if (!(x > 0.0)) return 0.0;
    if (std::isinf(x)) return 1.0;
    switch (tonemap) {
        case Tonemap::Clamp:
            return std::min(x, 1.0);
        case Tonemap::Reinhard:
            return x / (1.0 + x);
        case Tonemap::Aces: {
            double v = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
            return std::clamp(v, 0.0, 1.0);
        }
    }
    return 0.0;
}

double toneMap(double linear, const ToneMapping& mapping) {
    return applyTonemapOperator(linear * mapping.exposure, mapping.tonemap);
}

double srgbEncode(double linear) {
    double v = std::clamp(std::isnan(linear) ? 0.0 : linear, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double srgbDecode(double encoded) {
    double c = std::clamp(std::isnan(encoded) ? 0.0 : encoded, 0.0, 1.0);
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::uint8_t quantize8(double v) {
    double c = std::clamp(std::isnan(v) ? 0.0 : v, 0.0, 1.0);
    return std::uint8_t(std::lround(255.0 * c));
}

std::uint8_t encodeDisplay8(double linear, const ToneMapping& mapping) {
    return quantize8(srgbEncode(toneMap(linear, mapping)));
}

double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

std::optional<AutoExposure> autoExposure(const ImageRGBA& radiance) {
    std::vector<double> lit;
    lit.reserve(radiance.pixels.size() / 4);
    for (std::size_t i = 0; i + 3 < radiance.pixels.size(); i += 4) {
        const float* p = &radiance.pixels[i];
        if (!(p[3] > 0.0f)) continue;  // background
        const double y = luminance(p[0], p[1], p[2]);
        if (std::isfinite(y) && y > 0.0) lit.push_back(y);
    }
    if (lit.empty()) return std::nullopt;
    const std::size_t rank = std::size_t(std::ceil(kAutoExposurePercentile * double(lit.size())));
    const std::size_t k = std::clamp<std::size_t>(rank, 1, lit.size()) - 1;
    std::nth_element(lit.begin(), lit.begin() + std::ptrdiff_t(k), lit.end());
    AutoExposure out;
    out.percentile_luminance = lit[k];
    out.factor = kAutoExposureTarget / lit[k];
    out.lit_pixels = lit.size();
    return out;
}

}  // namespace gbr
