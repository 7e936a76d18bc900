// Tonemap chain (SPEC 6): each value below is computed in the test from the published
// formulas, independently of engine/image/tonemap.cpp.
#include "image/tonemap.h"

#include "image/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gbr {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double acesFit(double x) {
    double v = (2.51 * x * x + 0.03 * x) / (x * (2.43 * x + 0.59) + 0.14);
    return v < 0 ? 0 : (v > 1 ? 1 : v);
}

// The IEC 61966-2-1 curve written from the standard's text.
double srgbReference(double v) {
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

TEST(Tonemap, ClampAtKnownPoints) {
    EXPECT_DOUBLE_EQ(applyTonemapOperator(0.25, Tonemap::Clamp), 0.25);
    EXPECT_DOUBLE_EQ(applyTonemapOperator(1.0, Tonemap::Clamp), 1.0);
    EXPECT_DOUBLE_EQ(applyTonemapOperator(7.5, Tonemap::Clamp), 1.0);
}

TEST(Tonemap, ReinhardAtKnownPoints) {
    EXPECT_DOUBLE_EQ(applyTonemapOperator(1.0, Tonemap::Reinhard), 0.5);
    EXPECT_DOUBLE_EQ(applyTonemapOperator(3.0, Tonemap::Reinhard), 0.75);
    EXPECT_DOUBLE_EQ(applyTonemapOperator(0.25, Tonemap::Reinhard), 0.2);
}

TEST(Tonemap, AcesAtKnownPoints) {
    // At 1: (2.51 + 0.03) / (2.43 + 0.59 + 0.14) = 2.54 / 3.16.
    EXPECT_NEAR(applyTonemapOperator(1.0, Tonemap::Aces), 2.54 / 3.16, 1e-15);
    for (double x : {0.01, 0.18, 0.5, 2.0, 4.0})
        EXPECT_NEAR(applyTonemapOperator(x, Tonemap::Aces), acesFit(x), 1e-15) << x;
    // The fit tends to 2.51 / 2.43 > 1, so large values are clamped to exactly 1.
    EXPECT_DOUBLE_EQ(applyTonemapOperator(1000.0, Tonemap::Aces), 1.0);
}

TEST(Tonemap, ExposureMultipliesBeforeTheOperator) {
    EXPECT_DOUBLE_EQ(toneMap(0.25, {Tonemap::Clamp, 2.0}), 0.5);
    EXPECT_DOUBLE_EQ(toneMap(0.5, {Tonemap::Reinhard, 2.0}), 0.5);
    EXPECT_NEAR(toneMap(0.25, {Tonemap::Aces, 4.0}), acesFit(1.0), 1e-15);
}

TEST(Tonemap, NonFiniteAndNegativeInputsAreDefused) {
    for (Tonemap t : {Tonemap::Clamp, Tonemap::Reinhard, Tonemap::Aces}) {
        EXPECT_EQ(applyTonemapOperator(kNaN, t), 0.0);
        EXPECT_EQ(applyTonemapOperator(kInf, t), 1.0);
        EXPECT_EQ(applyTonemapOperator(-kInf, t), 0.0);
        EXPECT_EQ(applyTonemapOperator(-0.5, t), 0.0);
        EXPECT_EQ(encodeDisplay8(kNaN, {t, 1.0}), 0);
        EXPECT_EQ(encodeDisplay8(kInf, {t, 1.0}), 255);
    }
}

TEST(Tonemap, SrgbAtKnownPoints) {
    EXPECT_DOUBLE_EQ(srgbEncode(0.0), 0.0);
    EXPECT_NEAR(srgbEncode(1.0), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(srgbEncode(0.001), 0.01292);  // linear segment
    EXPECT_NEAR(srgbEncode(0.5), 1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055, 1e-15);
    EXPECT_NEAR(srgbEncode(0.5), 0.735356983052, 1e-11);
    EXPECT_DOUBLE_EQ(srgbEncode(2.0), 1.0);  // clamped
    EXPECT_DOUBLE_EQ(srgbEncode(-1.0), 0.0);
    EXPECT_NEAR(srgbDecode(0.5), std::pow((0.5 + 0.055) / 1.055, 2.4), 1e-15);
    EXPECT_DOUBLE_EQ(srgbDecode(0.02), 0.02 / 12.92);
}

TEST(Tonemap, SrgbCurveIsContinuousAtItsKnee) {
    // The standard's two pieces meet at 0.0031308 / 0.04045 up to the rounding of its published
    // constants (about 1e-8 here); a wrong exponent or offset would open a gap near 1e-3.
    const double knee = 0.0031308;
    EXPECT_NEAR(12.92 * knee, 1.055 * std::pow(knee, 1.0 / 2.4) - 0.055, 1e-7);
    EXPECT_NEAR(srgbEncode(knee - 1e-12), srgbEncode(knee + 1e-12), 1e-7);
    EXPECT_NEAR(srgbDecode(0.04045 - 1e-12), srgbDecode(0.04045 + 1e-12), 1e-8);
}

TEST(Tonemap, SrgbDecodeInvertsEncode) {
    for (int i = 0; i <= 1000; ++i) {
        double x = i / 1000.0;
        EXPECT_NEAR(srgbDecode(srgbEncode(x)), x, 1e-12) << x;
        EXPECT_NEAR(srgbEncode(x), srgbReference(x), 1e-15) << x;
    }
}

TEST(Tonemap, QuantizeRoundsToNearest) {
    EXPECT_EQ(quantize8(0.0), 0);
    EXPECT_EQ(quantize8(1.0), 255);
    EXPECT_EQ(quantize8(0.5), 128);  // 127.5 rounds up
    EXPECT_EQ(quantize8(1.0 / 255.0), 1);
    EXPECT_EQ(quantize8(0.49 / 255.0), 0);
    EXPECT_EQ(quantize8(3.0), 255);
    EXPECT_EQ(quantize8(-3.0), 0);
}

TEST(Tonemap, WholeChainMatchesTheFormulas) {
    // 0.5 under clamp: round(255 * 0.735357) = round(187.516) = 188.
    EXPECT_EQ(encodeDisplay8(0.5, {Tonemap::Clamp, 1.0}), 188);
    for (double x : {0.0, 0.002, 0.05, 0.18, 0.7, 1.3, 5.0}) {
        EXPECT_EQ(encodeDisplay8(x, {Tonemap::Clamp, 1.0}),
                  std::lround(255.0 * srgbReference(std::min(x, 1.0))));
        EXPECT_EQ(encodeDisplay8(x, {Tonemap::Reinhard, 1.0}),
                  std::lround(255.0 * srgbReference(x / (1.0 + x))));
        EXPECT_EQ(encodeDisplay8(x, {Tonemap::Aces, 0.5}),
                  std::lround(255.0 * srgbReference(acesFit(0.5 * x))));
    }
}

TEST(Tonemap, ChainIsMonotonic) {
    for (Tonemap t : {Tonemap::Clamp, Tonemap::Reinhard, Tonemap::Aces}) {
        int previous = 0;
        for (int i = 0; i <= 4000; ++i) {
            int v = encodeDisplay8(i / 400.0, {t, 1.0});
            EXPECT_GE(v, previous);
            previous = v;
        }
    }
}

// --exposure X: a multiplier on the linear value before the operator (SPEC 6).
TEST(Exposure, HalfHalvesTheLinearValueBeforeTheOperator) {
    for (double x : {0.01, 0.2, 0.7, 1.5, 3.0}) {
        EXPECT_DOUBLE_EQ(toneMap(x, {Tonemap::Clamp, 0.5}), std::min(0.5 * x, 1.0));
        EXPECT_DOUBLE_EQ(toneMap(x, {Tonemap::Reinhard, 0.5}), 0.5 * x / (1.0 + 0.5 * x));
    }
}

// An image of `lit` covered grey pixels of luminance 1, 2, ..., lit (in a shuffled order),
// plus background pixels far brighter than any of them (A = 0: they must not count).
ImageRGBA greyRamp(int lit, int background) {
    ImageRGBA image;
    image.width = lit + background;
    image.height = 1;
    for (int i = 0; i < lit; ++i) {
        const float v = float((i * 37) % lit + 1);
        image.pixels.insert(image.pixels.end(), {v, v, v, 1.0f});
    }
    for (int i = 0; i < background; ++i) image.pixels.insert(image.pixels.end(), {1e6f, 1e6f, 1e6f, 0.0f});
    return image;
}

TEST(Exposure, AutoMapsTheNinetyNinthPercentileOfLitPixelsToNineTenths) {
    // 200 lit pixels: the nearest rank ceil(0.99 x 200) = 198, luminance 198.
    const auto exposure = autoExposure(greyRamp(200, 50));
    ASSERT_TRUE(exposure.has_value());
    EXPECT_EQ(exposure->lit_pixels, 200u);
    EXPECT_DOUBLE_EQ(exposure->percentile_luminance, 198.0);
    EXPECT_DOUBLE_EQ(exposure->factor, 0.9 / 198.0);
    // Exposed by it, that pixel shows at 0.9 with clamp, and only the two brighter ones clip.
    EXPECT_NEAR(toneMap(198.0, {Tonemap::Clamp, exposure->factor}), 0.9, 1e-12);
    EXPECT_LT(toneMap(199.0, {Tonemap::Clamp, exposure->factor}), 1.0);
}

TEST(Exposure, AutoCountsOnlyCoveredFiniteLitPixelsWithRec709Luminance) {
    ImageRGBA image;
    image.width = 5;
    image.height = 1;
    image.pixels = {0, 0, 0, 1,                // covered, unlit: not counted
                    std::numeric_limits<float>::quiet_NaN(), 1, 1, 1,  // not finite: not counted
                    1, 0, 0, 1,                // pure red: luminance 0.2126
                    0, 1, 0, 1,                // pure green: 0.7152
                    100, 100, 100, 0};         // background
    const auto exposure = autoExposure(image);
    ASSERT_TRUE(exposure.has_value());
    EXPECT_EQ(exposure->lit_pixels, 2u);
    EXPECT_DOUBLE_EQ(exposure->percentile_luminance, luminance(0.0, 1.0, 0.0));
    EXPECT_NEAR(luminance(0.0, 1.0, 0.0), 0.7152, 1e-12);
}

TEST(Exposure, AutoHasNothingToExposeWithoutALitPixel) {
    EXPECT_FALSE(autoExposure(greyRamp(0, 10)).has_value());
    EXPECT_FALSE(autoExposure(ImageRGBA{}).has_value());
}

}  // namespace
}  // namespace gbr
