// Error metrics (SPEC 8) on hand-made images whose answers are worked out in the comments.
#include "image/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gbr {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

ImageRGBA flat(int w, int h, float v, float alpha = 1.0f) {
    ImageRGBA image{w, h, std::vector<float>(std::size_t(w) * h * 4)};
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        image.pixels[i] = image.pixels[i + 1] = image.pixels[i + 2] = v;
        image.pixels[i + 3] = alpha;
    }
    return image;
}

ChannelImage channels(int w, int h, std::vector<ImageChannel> list) {
    ChannelImage image;
    image.width = w;
    image.height = h;
    image.channels = std::move(list);
    return image;
}

// 2x2 grey 0.5 against the same with A's top-left red channel at 1.0.
Result<ImageMetrics> onePixelOffByHalf() {
    ImageRGBA b = flat(2, 2, 0.5f);
    ImageRGBA a = b;
    a.at(0, 0)[0] = 1.0f;
    return compareImages(a, b);
}

TEST(Metrics, IdenticalImages) {
    ImageRGBA a = flat(3, 2, 0.3f);
    auto m = compareImages(a, a);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_EQ(m->compared_pixels, 6u);
    EXPECT_EQ(m->max_abs, 0.0);
    EXPECT_EQ(m->rmse, 0.0);
    EXPECT_EQ(m->relative_rmse, 0.0);
    EXPECT_TRUE(std::isinf(m->psnr_db) && m->psnr_db > 0);
    EXPECT_EQ(m->pixels_over_one_step, 0u);
    EXPECT_FLOAT_EQ(m->peak_radiance_b, 0.3f);
    EXPECT_FALSE(exceedsThresholds(*m, 0.0, 100.0));
    EXPECT_NE(formatMetrics(*m).find("psnr 8-bit: inf dB"), std::string::npos);
    EXPECT_NE(metricsToJson(*m).find("\"psnr_db\": null"), std::string::npos);
}

TEST(Metrics, OnePixelOffByHalf) {
    // 2x2 grey 0.5; A's top-left red channel is 1.0. Over 4 pixels x 3 channels:
    // sum d^2 = 0.25, RMSE = sqrt(0.25 / 12); RMS of B = 0.5, relative = RMSE / 0.5.
    // 8-bit (clamp): 1.0 -> 255, 0.5 -> round(255 * 0.7353570) = 188; the one difference
    // is 67, MSE8 = 67^2 / 12, PSNR = 10 log10(255^2 * 12 / 67^2).
    auto m = onePixelOffByHalf();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->compared_pixels, 4u);
    EXPECT_DOUBLE_EQ(m->max_abs, 0.5);
    const double rmse = std::sqrt(0.25 / 12.0);
    EXPECT_DOUBLE_EQ(m->rmse, rmse);
    EXPECT_DOUBLE_EQ(m->relative_rmse, rmse / 0.5);
    EXPECT_NEAR(m->psnr_db, 10.0 * std::log10(255.0 * 255.0 * 12.0 / (67.0 * 67.0)), 1e-12);
    EXPECT_EQ(m->pixels_over_one_step, 1u);
    EXPECT_DOUBLE_EQ(m->peak_radiance_b, 0.5);

    EXPECT_TRUE(exceedsThresholds(*m, 0.4, std::nullopt));
    EXPECT_FALSE(exceedsThresholds(*m, 0.5, std::nullopt));
    EXPECT_TRUE(exceedsThresholds(*m, std::nullopt, 30.0));  // PSNR is about 22.4 dB
    EXPECT_FALSE(exceedsThresholds(*m, std::nullopt, 20.0));
    EXPECT_FALSE(exceedsThresholds(*m, std::nullopt, std::nullopt));
    EXPECT_NE(formatMetrics(*m).find("max abs error: 0.5\n"), std::string::npos);
}

TEST(Metrics, OneStepIsNotOverOneStep) {
    // 8-bit codes 188 vs 189: a difference of exactly 1 is within tolerance.
    ImageRGBA b = flat(1, 1, float(srgbDecode(188.0 / 255.0)));
    ImageRGBA a = flat(1, 1, float(srgbDecode(189.0 / 255.0)));
    auto m = compareImages(a, b);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->pixels_over_one_step, 0u);
    EXPECT_NEAR(m->psnr_db, 10.0 * std::log10(255.0 * 255.0), 1e-9);  // MSE8 = 1
    a = flat(1, 1, float(srgbDecode(190.0 / 255.0)));
    EXPECT_EQ(compareImages(a, b)->pixels_over_one_step, 1u);
}

TEST(Metrics, TonemapOptionDecidesTheEightBitComparison) {
    // 2 and 3 both clamp to white, but differ under reinhard (2/3 vs 3/4).
    ImageRGBA a = flat(1, 1, 2.0f), b = flat(1, 1, 3.0f);
    auto clamp = compareImages(a, b);
    ASSERT_TRUE(clamp);
    EXPECT_TRUE(std::isinf(clamp->psnr_db));
    EXPECT_DOUBLE_EQ(clamp->max_abs, 1.0);
    MetricsOptions options;
    options.tonemap = {Tonemap::Reinhard, 1.0};
    auto reinhard = compareImages(a, b, options);
    ASSERT_TRUE(reinhard);
    EXPECT_FALSE(std::isinf(reinhard->psnr_db));
    EXPECT_EQ(reinhard->pixels_over_one_step, 1u);
}

TEST(Metrics, AlphaDecidesCoverage) {
    // B's right pixel is background (A = 0): only the left pixel is compared.
    ImageRGBA a = flat(2, 1, 0.5f), b = flat(2, 1, 0.5f);
    a.at(1, 0)[0] = 9.0f;
    b.at(1, 0)[3] = 0.0f;
    auto m = compareImages(a, b);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->surface_pixels, 1u);
    EXPECT_EQ(m->one_sided_pixels, 1u);
    EXPECT_EQ(m->compared_pixels, 1u);
    EXPECT_EQ(m->max_abs, 0.0);
    EXPECT_FALSE(m->has_triangle_ids);
    // No pixel seen by either image: nothing compared, nothing differs.
    ImageRGBA none = flat(2, 1, 0.5f, 0.0f);
    auto empty = compareImages(none, none);
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->compared_pixels, 0u);
    EXPECT_TRUE(std::isinf(empty->psnr_db));
}

TEST(Metrics, TriangleIdsMeasureCoverageMismatchApart) {
    // 4x1. Pixel 0: same triangle (0, 0). Pixel 1: object 0, primitives 1 vs 2.
    // Pixel 2: A sees background, B triangle (0, 3). Pixel 3: background in both.
    // Either-sees pixels: 3; differing: 2 -> share 2/3. Only pixel 0 is compared.
    auto a = channels(4, 1, {{"R", {0.5f, 5.0f, 0.0f, 0.0f}}, {"G", {0.5f, 5.0f, 0.0f, 0.0f}},
                             {"B", {0.5f, 5.0f, 0.0f, 0.0f}},
                             {"object.X", {0.0f, 0.0f, -1.0f, -1.0f}},
                             {"primitive.X", {0.0f, 1.0f, -1.0f, -1.0f}}});
    auto b = channels(4, 1, {{"R", {0.25f, 0.5f, 3.0f, 0.0f}}, {"G", {0.5f, 0.5f, 3.0f, 0.0f}},
                             {"B", {0.5f, 0.5f, 3.0f, 0.0f}},
                             {"A", {1.0f, 1.0f, 1.0f, 1.0f}},  // object wins over alpha
                             {"object.X", {0.0f, 0.0f, 0.0f, -1.0f}},
                             {"primitive.X", {0.0f, 2.0f, 3.0f, -1.0f}}});
    auto m = compareImages(a, b);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(m->has_triangle_ids);
    EXPECT_EQ(m->surface_pixels, 2u);
    EXPECT_EQ(m->one_sided_pixels, 1u);
    EXPECT_EQ(m->triangle_mismatch_pixels, 1u);
    EXPECT_DOUBLE_EQ(m->coverage_mismatch_share, 2.0 / 3.0);
    EXPECT_EQ(m->compared_pixels, 1u);
    EXPECT_DOUBLE_EQ(m->max_abs, 0.25);
    EXPECT_DOUBLE_EQ(m->rmse, std::sqrt(0.25 * 0.25 / 3.0));
    EXPECT_DOUBLE_EQ(m->peak_radiance_b, 0.5);
    EXPECT_NE(formatMetrics(*m).find("coverage mismatch share: 0.666667"), std::string::npos);
}

TEST(Metrics, NanAndInfAreCountedPerImageAndFailThresholds) {
    ImageRGBA a = flat(3, 1, 0.5f), b = flat(3, 1, 0.5f);
    a.at(0, 0)[1] = kNaN;
    a.at(1, 0)[0] = kInf;
    a.at(1, 0)[2] = kNaN;  // NaN and Inf in one pixel: counted as NaN
    b.at(2, 0)[3] = -kInf;  // in alpha: counted, and the pixel is then not a surface
    auto m = compareImages(a, b);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->nonfinite_a.nan_pixels, 2u);
    EXPECT_EQ(m->nonfinite_a.inf_pixels, 0u);
    EXPECT_EQ(m->nonfinite_b.nan_pixels, 0u);
    EXPECT_EQ(m->nonfinite_b.inf_pixels, 1u);
    EXPECT_EQ(m->nonfinite_excluded_pixels, 2u);
    EXPECT_EQ(m->one_sided_pixels, 1u);
    EXPECT_EQ(m->compared_pixels, 0u);
    EXPECT_TRUE(std::isfinite(m->rmse));
    EXPECT_FALSE(exceedsThresholds(*m, std::nullopt, std::nullopt));
    EXPECT_TRUE(exceedsThresholds(*m, 1e9, std::nullopt));
    EXPECT_TRUE(exceedsThresholds(*m, std::nullopt, 0.0));
    EXPECT_NE(formatMetrics(*m).find("nan pixels: A 2, B 0"), std::string::npos);
}

TEST(Metrics, RelativeRmseAgainstBlackReference) {
    ImageRGBA black = flat(1, 1, 0.0f);
    EXPECT_EQ(compareImages(black, black)->relative_rmse, 0.0);
    auto m = compareImages(flat(1, 1, 0.1f), black);
    ASSERT_TRUE(m);
    EXPECT_TRUE(std::isinf(m->relative_rmse));
    EXPECT_NE(metricsToJson(*m).find("\"relative_rmse\": null"), std::string::npos);
}

TEST(Metrics, ChannelAndRgbaOverloadsAgree) {
    ImageRGBA a = flat(2, 2, 0.2f), b = flat(2, 2, 0.3f);
    a.at(1, 1)[2] = 0.9f;
    auto toChannels = [](const ImageRGBA& img) {
        std::vector<ImageChannel> list = {{"R", {}}, {"G", {}}, {"B", {}}, {"A", {}}};
        for (std::size_t i = 0; i < img.pixels.size(); ++i)
            list[i % 4].values.push_back(img.pixels[i]);
        return channels(img.width, img.height, list);
    };
    auto m1 = compareImages(a, b);
    auto m2 = compareImages(toChannels(a), toChannels(b));
    ASSERT_TRUE(m1 && m2);
    EXPECT_EQ(formatMetrics(*m1), formatMetrics(*m2));
}

TEST(Metrics, BadInputsAreErrorsNamingTheImages) {
    MetricsOptions options;
    options.label_a = "gpu.exr";
    options.label_b = "ref.exr";
    auto size = compareImages(flat(2, 2, 0.0f), flat(2, 3, 0.0f), options);
    ASSERT_FALSE(size);
    EXPECT_EQ(size.error().code, ExitCode::BadInput);
    EXPECT_EQ(size.error().message,
              "cannot compare images of different sizes: gpu.exr is 2x2, ref.exr is 2x3");
    auto missing = compareImages(channels(1, 1, {{"R", {0.0f}}, {"G", {0.0f}}}),
                                 channels(1, 1, {{"R", {0.0f}}, {"G", {0.0f}}, {"B", {0.0f}}}),
                                 options);
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("gpu.exr: has no B channel"), std::string::npos);
}

// --- The verdict line of `gbr diff`: each given threshold named with its value and limit.

// 12x8 images, every pixel a surface. B is shadowed (count 1) on the 4x4 square x, y in 4..7,
// 2..5. The band's rule (docs/shadows.md): a misclassified pixel is in the band when a pixel
// within R of it (centre to centre) has another count in B than it has.
ChannelImage shadowImage(const std::vector<std::pair<int, int>>& shadowed_pixels) {
    const int w = 12, h = 8;
    std::vector<float> zeros(std::size_t(w) * h, 0.0f), counts = zeros;
    for (auto [x, y] : shadowed_pixels) counts[std::size_t(y) * w + x] = 1.0f;
    return channels(w, h, {{"R", zeros}, {"G", zeros}, {"B", zeros}, {"A", std::vector<float>(zeros.size(), 1.0f)},
                           {"shadowed.X", counts}});
}

std::vector<std::pair<int, int>> square(int x0, int y0, int side) {
    std::vector<std::pair<int, int>> pixels;
    for (int y = y0; y < y0 + side; ++y)
        for (int x = x0; x < x0 + side; ++x) pixels.push_back({x, y});
    return pixels;
}

TEST(MetricsShadow, MisclassifiedPixelsInTotalAndOutsideTheBand) {
    const ChannelImage b = shadowImage(square(4, 2, 4));
    // A's square one column to the right: column x = 4 lit (B shadowed), column x = 8 shadowed
    // (B lit): 8 misclassified, each beside a pixel of the other class in B (distance 1).
    auto shifted = compareImages(shadowImage(square(5, 2, 4)), b);
    ASSERT_TRUE(shifted) << shifted.error().message;
    ASSERT_TRUE(shifted->shadow);
    EXPECT_EQ(shifted->shadow->compared_pixels, 96u);
    EXPECT_EQ(shifted->shadow->shadowed_pixels_b, 16u);
    EXPECT_EQ(shifted->shadow->misclassified_pixels, 8u);
    EXPECT_EQ(shifted->shadow->misclassified_outside_band, 0u);
    // A band of 0 holds no pixel: every misclassified pixel is outside it.
    MetricsOptions no_band;
    no_band.shadow_band_px = 0.0;
    auto zero = compareImages(shadowImage(square(5, 2, 4)), b, no_band);
    ASSERT_TRUE(zero && zero->shadow);
    EXPECT_EQ(zero->shadow->misclassified_outside_band, 8u);

    // A shadows nothing: the 16 pixels of B's square are misclassified; the 4 at its centre
    // (x 5..6, y 3..4) are 2 pixels or more from every lit pixel of B, outside R = 1.5 (the
    // nearest diagonal lies at sqrt(2) ~ 1.41 only from the ring).
    auto none = compareImages(shadowImage({}), b);
    ASSERT_TRUE(none && none->shadow);
    EXPECT_EQ(none->shadow->misclassified_pixels, 16u);
    EXPECT_EQ(none->shadow->misclassified_outside_band, 4u);
    MetricsOptions wide;
    wide.shadow_band_px = 2.0;  // every pixel of the square lies within 2 of a lit one
    auto wide_none = compareImages(shadowImage({}), b, wide);
    ASSERT_TRUE(wide_none && wide_none->shadow);
    EXPECT_EQ(wide_none->shadow->misclassified_outside_band, 0u);

    // One stray shadowed pixel far from B's square: misclassified outside the band.
    auto stray_pixels = square(4, 2, 4);
    stray_pixels.push_back({0, 7});
    auto stray = compareImages(shadowImage(stray_pixels), b);
    ASSERT_TRUE(stray && stray->shadow);
    EXPECT_EQ(stray->shadow->misclassified_pixels, 1u);
    EXPECT_EQ(stray->shadow->misclassified_outside_band, 1u);
    EXPECT_NE(formatMetrics(*stray).find("shadow misclassified outside band: 1 ("), std::string::npos);
    EXPECT_NE(metricsToJson(*stray).find("\"misclassified_outside_band\": 1}"), std::string::npos);
}

TEST(MetricsShadow, OnlyWhenBothCarryShadowed) {
    // Without shadowed.X in either image no shadow measure is made or printed.
    ChannelImage b = shadowImage(square(4, 2, 4));
    ChannelImage a = b;
    a.channels.pop_back();
    auto m = compareImages(a, b);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_FALSE(m->shadow);
    EXPECT_EQ(formatMetrics(*m).find("shadow"), std::string::npos);
    EXPECT_EQ(metricsToJson(*m).find("shadow"), std::string::npos);
}

TEST(MetricsVerdict, NamesEachThresholdWithMeasuredValueAndLimit) {
    // The OnePixelOffByHalf pair: max abs 0.5, PSNR 10 log10(255^2 12 / 67^2) = 22.4011 dB
    // (printed with 6 significant digits).
    auto m = onePixelOffByHalf();
    ASSERT_TRUE(m);
    ASSERT_NEAR(m->psnr_db, 22.4011, 5e-5);
    EXPECT_EQ(formatVerdict(checkThresholds(*m, 0.1, 20.0)),
              "FAIL: max-abs 0.5 > 0.1; PASS: min-psnr 22.4011 >= 20");
    EXPECT_EQ(formatVerdict(checkThresholds(*m, 0.5, 30.0)),
              "PASS: max-abs 0.5 <= 0.5; FAIL: min-psnr 22.4011 < 30");
    EXPECT_EQ(formatVerdict(checkThresholds(*m, std::nullopt, 22.0)), "PASS: min-psnr 22.4011 >= 22");
    EXPECT_TRUE(checkThresholds(*m, std::nullopt, std::nullopt).empty());
    const std::string json = metricsToJson(*m, checkThresholds(*m, 0.1, 20.0));
    EXPECT_NE(json.find(R"("checks": [{"name": "max-abs", "passed": false, "text": "max-abs 0.5 > 0.1"}, )"
                        R"({"name": "min-psnr", "passed": true, "text": "min-psnr 22.4011 >= 20"}], "pass": false})"),
              std::string::npos)
        << json;
}

TEST(MetricsVerdict, IdenticalImagesPassWithInfinitePsnr) {
    ImageRGBA a = flat(2, 1, 0.3f);
    auto m = compareImages(a, a);
    ASSERT_TRUE(m);
    EXPECT_EQ(formatVerdict(checkThresholds(*m, 0.0, 40.0)), "PASS: max-abs 0 <= 0; PASS: min-psnr inf >= 40");
    EXPECT_NE(metricsToJson(*m, checkThresholds(*m, 0.0, 40.0)).find(R"("pass": true})"), std::string::npos);
}

TEST(MetricsVerdict, NonFinitePixelsAddAFailedCheckOnlyWhenAThresholdIsGiven) {
    ImageRGBA a = flat(2, 1, 0.5f), b = flat(2, 1, 0.5f);
    a.at(0, 0)[1] = kNaN;
    auto m = compareImages(a, b);
    ASSERT_TRUE(m);
    EXPECT_EQ(formatVerdict(checkThresholds(*m, 1.0, std::nullopt)),
              "PASS: max-abs 0 <= 1; FAIL: finite: NaN or Inf pixels in A 1, in B 0 (must be 0)");
    EXPECT_TRUE(checkThresholds(*m, std::nullopt, std::nullopt).empty());
}

TEST(MetricsVerdict, TonemapAndExposureChangeOnlyTheEightBitMeasures) {
    // B = 2.0 and A = 3.0 everywhere: both clamp to 255 (PSNR inf); reinhard maps them to
    // 2/3 and 3/4, which encode to different 8-bit values; the float errors stay |3 - 2| = 1.
    ImageRGBA a = flat(2, 2, 3.0f), b = flat(2, 2, 2.0f);
    auto clamp = compareImages(a, b);
    MetricsOptions reinhard;
    reinhard.tonemap = {Tonemap::Reinhard, 1.0};
    auto mapped = compareImages(a, b, reinhard);
    MetricsOptions dark;
    dark.tonemap = {Tonemap::Clamp, 0.25};  // 0.75 and 0.5: distinct below the clamp
    auto exposed = compareImages(a, b, dark);
    ASSERT_TRUE(clamp && mapped && exposed);
    EXPECT_TRUE(std::isinf(clamp->psnr_db));
    EXPECT_TRUE(std::isfinite(mapped->psnr_db));
    EXPECT_TRUE(std::isfinite(exposed->psnr_db));
    EXPECT_EQ(mapped->pixels_over_one_step, 4u);
    for (const auto* m : {&*clamp, &*mapped, &*exposed}) EXPECT_DOUBLE_EQ(m->max_abs, 1.0);
    EXPECT_NE(formatMetrics(*mapped).find("(reinhard, exposure 1)"), std::string::npos);
}

}  // namespace
}  // namespace gbr
