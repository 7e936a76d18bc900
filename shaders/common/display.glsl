// Display encoding on the GPU (gbr view): exposure, the tonemap operator, the sRGB transfer
// function and 8-bit quantisation, function for function as engine/image/tonemap.cpp does
// them on the CPU for PNGs, so that the window shows what `gbr render` writes.
#include "common/srgb.glsl"

// Operators, as Tonemap in scene/scene.h orders them.
#define GBR_TONEMAP_CLAMP 0
#define GBR_TONEMAP_REINHARD 1
#define GBR_TONEMAP_ACES 2

// applyTonemapOperator: NaN and x <= 0 give 0, +Inf gives 1.
float applyTonemapOperator(float x, int tonemap) {
    if (isnan(x) || !(x > 0.0)) return 0.0;
    if (isinf(x)) return 1.0;
    if (tonemap == GBR_TONEMAP_CLAMP) return min(x, 1.0);
    if (tonemap == GBR_TONEMAP_REINHARD) return x / (1.0 + x);
    // ACES (Narkowicz 2015) reaches 1 at x = 7.24 and stays above it; from 8 on the answer is
    // the clamp's 1, and float would overflow x * x for x > 1.8e19 (double, on the CPU, does not).
    if (x >= 8.0) return 1.0;
    float v = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
    return clamp(v, 0.0, 1.0);
}

// quantize8: round(255 v) for v clamped to [0, 1], as the UNORM8 value k / 255 that the
// target then stores exactly (rounding half up, as lround does for v >= 0).
float quantize8(float v) {
    float c = clamp(isnan(v) ? 0.0 : v, 0.0, 1.0);
    return floor(255.0 * c + 0.5) / 255.0;
}

vec3 quantize8(vec3 v) { return vec3(quantize8(v.r), quantize8(v.g), quantize8(v.b)); }

// encodeDisplay8 per channel: exposure, operator, sRGB, quantisation.
vec3 encodeDisplay8(vec3 linear, float exposure, int tonemap) {
    vec3 out_value;
    for (int c = 0; c < 3; ++c)
        out_value[c] = quantize8(srgbEncode(applyTonemapOperator(linear[c] * exposure, tonemap)));
    return out_value;
}
