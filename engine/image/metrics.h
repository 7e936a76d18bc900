// Image error metrics (SPEC 8), for `gbr diff` and the benchmark. No GL, no I/O.
//
// A is the image under test, B the reference. Every definition below is written out, with
// its edge cases, in docs/image-formats.md; the comments here are the short form.
#pragma once

#include "image/image.h"
#include "image/tonemap.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gbr {

struct MetricsOptions {
    ToneMapping tonemap{};  // how both images become 8-bit for PSNR and the over-1/255 count
    std::string label_a = "A";  // names used in error messages (normally the file names)
    std::string label_b = "B";
    // The shadow edge band of the shadowed comparison, in pixels (docs/shadows.md, "gbr diff").
    double shadow_band_px = 1.5;
};

// The per-pixel shadow classification of A against B, when both carry shadowed.X (SPEC 7:
// per pixel, how many shadow-casting lights reach the surface but are occluded).
struct ShadowMetrics {
    double band_px = 0.0;                // R: the band's radius, in pixels
    std::size_t compared_pixels = 0;     // as the shading: both see a surface, same triangle
    std::size_t shadowed_pixels_b = 0;   // of those, B's count is > 0
    std::size_t misclassified_pixels = 0;  // of those, the two counts differ
    // Misclassified pixels P with no pixel Q within R of P (pixel centres) that sees a surface
    // in B and has another count in B than P: misclassified away from B's shadow boundaries.
    std::size_t misclassified_outside_band = 0;
};

struct NonFiniteCounts {
    std::size_t nan_pixels = 0;  // pixels with a NaN in any of R, G, B, A (over all pixels)
    std::size_t inf_pixels = 0;  // pixels with a +-Inf in any of R, G, B, A (and no NaN)
};

struct ImageMetrics {
    int width = 0;
    int height = 0;
    // Coverage. A pixel "sees a surface" in an image when its object channel is >= 0, or,
    // without one, when its A channel is > 0, or, with neither, always.
    std::size_t surface_pixels = 0;     // both images see a surface
    std::size_t one_sided_pixels = 0;   // exactly one image does (excluded from the errors)
    bool has_triangle_ids = false;      // both images carry object and primitive
    std::size_t triangle_mismatch_pixels = 0;  // both see a surface, (object, primitive) differ
    // With triangle ids: pixels where either sees a surface and the visible (object,
    // primitive) differs, i.e. one_sided + triangle_mismatch, over the pixels where either
    // sees a surface. 0 when no pixel sees a surface or without ids.
    double coverage_mismatch_share = 0.0;
    std::size_t nonfinite_excluded_pixels = 0;  // surface pixels with non-finite RGB in A or B
    // The shading error is measured over these: surface pixels, less triangle mismatches, less
    // pixels with a non-finite R, G or B in either image (those are counted below instead).
    std::size_t compared_pixels = 0;

    // Over the compared pixels and the channels R, G, B.
    double max_abs = 0.0;        // max |A - B|
    double rmse = 0.0;           // sqrt(sum (A - B)^2 / (3 N))
    double relative_rmse = 0.0;  // rmse / sqrt(sum B^2 / (3 N)); 0 if both 0, +inf if only B's
    double psnr_db = 0.0;        // 10 log10(255^2 / MSE of the 8-bit values); +inf if identical
    std::size_t pixels_over_one_step = 0;  // any channel's 8-bit values differ by more than 1
    double peak_radiance_b = 0.0;          // max over compared pixels of max(R, G, B) of B

    NonFiniteCounts nonfinite_a;
    NonFiniteCounts nonfinite_b;
    ToneMapping tonemap{};  // the one the 8-bit values were made with (from MetricsOptions)
    std::optional<ShadowMetrics> shadow;  // only when both images carry shadowed.X
};

// Needs R, G, B in both (A, object, primitive optional). Differing sizes or a missing colour
// channel are BadInput errors naming the labels.
Result<ImageMetrics> compareImages(const ChannelImage& a, const ChannelImage& b,
                                   const MetricsOptions& options = {});
Result<ImageMetrics> compareImages(const ImageRGBA& a, const ImageRGBA& b,
                                   const MetricsOptions& options = {});

// The table `gbr diff` prints: one metric per line, "name: value"; +inf prints as "inf".
std::string formatMetrics(const ImageMetrics& metrics);
// The same values as one JSON object; non-finite numbers (an identical pair's PSNR) are null.
std::string metricsToJson(const ImageMetrics& metrics);

// One threshold of `gbr diff` as it was met: `text` names it with the measured value and the
// limit, e.g. "max-abs 0.5 > 0.1" (failed) or "min-psnr 41.2 >= 40" (passed).
struct ThresholdCheck {
    std::string name;  // "max-abs", "min-psnr", "finite"
    bool passed = true;
    std::string text;
};

// The given thresholds, in the order max-abs, min-psnr: max_abs <= max_abs_limit and psnr_db
// >= min_psnr pass. When any threshold is given and either image holds a NaN or Inf pixel, a
// failed "finite" check follows (SPEC 4.3 forbids them, and an error measure cannot see
// them). No threshold given: no checks.
std::vector<ThresholdCheck> checkThresholds(const ImageMetrics& metrics,
                                            std::optional<double> max_abs_limit,
                                            std::optional<double> min_psnr);

// The verdict line of `gbr diff`: each check as "PASS: text" or "FAIL: text", joined by "; ".
std::string formatVerdict(const std::vector<ThresholdCheck>& checks);

// metricsToJson plus "checks": [{"name", "passed", "text"}, ...] and "pass" (all passed).
std::string metricsToJson(const ImageMetrics& metrics, const std::vector<ThresholdCheck>& checks);

// True when any check of checkThresholds fails.
bool exceedsThresholds(const ImageMetrics& metrics, std::optional<double> max_abs_limit,
                       std::optional<double> min_psnr);

}  // namespace gbr
