// Linear radiance to display values (SPEC 6): exposure, then the tonemap operator, then the
// sRGB transfer function, then 8-bit quantisation. Per channel, in double.
//
// This is the only implementation: writePng encodes with it and the metrics (SPEC 8) compare
// 8-bit images made by it, so a PNG on disk and the PSNR printed by `gbr diff` always agree.
#pragma once

#include "image/tonemap_kind.h"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace gbr {

struct ImageRGBA;  // image/image.h, which includes this header

struct ToneMapping {
    Tonemap tonemap = Tonemap::Clamp;
    double exposure = 1.0;  // a multiplier on linear radiance (1 = unchanged)
};

// The operator alone, on an exposed value x: clamp min(x, 1); reinhard x / (1 + x);
// aces (Narkowicz 2015) (2.51x^2 + 0.03x) / (x(2.43x + 0.59) + 0.14), clamped to [0, 1].
// Defensive for values the renderer must never produce: NaN and x <= 0 give 0, +Inf gives 1.
double applyTonemapOperator(double x, Tonemap tonemap);

// Exposure then operator: the display-linear value in [0, 1].
double toneMap(double linear, const ToneMapping& mapping);

// The exact piecewise IEC 61966-2-1 curve, linear [0, 1] <-> encoded [0, 1]; inputs outside
// [0, 1] are clamped first.
double srgbEncode(double linear);
double srgbDecode(double encoded);

// round(255 * v) for v clamped to [0, 1].
std::uint8_t quantize8(double v);

// The whole chain for one channel: what writePng stores.
std::uint8_t encodeDisplay8(double linear, const ToneMapping& mapping);

// Rec. 709 / sRGB relative luminance of linear RGB.
double luminance(double r, double g, double b);

// `--exposure auto` (SPEC 1): the factor that maps the 99th percentile of the lit pixels'
// luminance to 0.9 before the tonemap. Lit pixels are covered (A > 0) with a finite luminance
// above 0; the percentile is the nearest rank, the ceil(0.99 n)-th smallest. docs/cli.md says why.
inline constexpr double kAutoExposurePercentile = 0.99;
inline constexpr double kAutoExposureTarget = 0.9;
struct AutoExposure {
    double factor = 1.0;
    double percentile_luminance = 0.0;  // the luminance mapped to kAutoExposureTarget
    std::size_t lit_pixels = 0;
};
// nullopt when no pixel is lit (nothing to expose for: keep the exposure as it is).
std::optional<AutoExposure> autoExposure(const ImageRGBA& radiance);

}  // namespace gbr
