// Text forms of ImageMetrics: the table of `gbr diff` and a JSON object for --stats and bench.
#include "image/metrics.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace gbr {
namespace {

// %.6g, with infinities as "inf" / "-inf" on every platform.
std::string number(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "nan";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

std::string jsonNumber(double v) { return std::isfinite(v) ? number(v) : "null"; }

const char* tonemapName(Tonemap t) {
    switch (t) {
        case Tonemap::Clamp: return "clamp";
        case Tonemap::Reinhard: return "reinhard";
        case Tonemap::Aces: return "aces";
    }
    return "?";
}

}  // namespace

std::string formatMetrics(const ImageMetrics& m) {
    std::string out;
    auto line = [&](const std::string& name, const std::string& value) {
        out += name + ": " + value + "\n";
    };
    auto count = [](std::size_t n) { return std::to_string(n); };
    line("size", std::to_string(m.width) + "x" + std::to_string(m.height));
    line("surface pixels", count(m.surface_pixels));
    line("one-sided coverage pixels", count(m.one_sided_pixels));
    if (m.has_triangle_ids) {
        line("triangle mismatch pixels", count(m.triangle_mismatch_pixels));
        line("coverage mismatch share", number(m.coverage_mismatch_share) + " (" +
                                            number(100.0 * m.coverage_mismatch_share) + "%)");
    }
    if (m.nonfinite_excluded_pixels > 0)
        line("non-finite pixels excluded", count(m.nonfinite_excluded_pixels));
    line("compared pixels", count(m.compared_pixels));
    line("max abs error", number(m.max_abs));
    line("rmse", number(m.rmse));
    line("relative rmse", number(m.relative_rmse));
    line("psnr 8-bit", number(m.psnr_db) + " dB (" + tonemapName(m.tonemap.tonemap) +
                           ", exposure " + number(m.tonemap.exposure) + ")");
    line("pixels over 1/255", count(m.pixels_over_one_step));
    line("nan pixels", "A " + count(m.nonfinite_a.nan_pixels) + ", B " +
                           count(m.nonfinite_b.nan_pixels));
    line("inf pixels", "A " + count(m.nonfinite_a.inf_pixels) + ", B " +
                           count(m.nonfinite_b.inf_pixels));
    line("peak radiance B", number(m.peak_radiance_b));
    if (m.shadow) {
        const ShadowMetrics& s = *m.shadow;
        auto share = [&](std::size_t k) {
            return s.compared_pixels ? number(100.0 * double(k) / double(s.compared_pixels)) + "%" : "0%";
        };
        line("shadow compared pixels", count(s.compared_pixels) + " (B shadowed " +
                                           count(s.shadowed_pixels_b) + ")");
        line("shadow misclassified pixels", count(s.misclassified_pixels) + " (" +
                                                share(s.misclassified_pixels) + ")");
        line("shadow misclassified outside band", count(s.misclassified_outside_band) + " (" +
                                                      share(s.misclassified_outside_band) +
                                                      ", band " + number(s.band_px) + " px)");
    }
    return out;
}

std::vector<ThresholdCheck> checkThresholds(const ImageMetrics& m,
                                            std::optional<double> max_abs_limit,
                                            std::optional<double> min_psnr) {
    std::vector<ThresholdCheck> checks;
    if (max_abs_limit) {
        // Written so that a NaN measurement fails (it is never <= anything).
        const bool passed = m.max_abs <= *max_abs_limit;
        checks.push_back({"max-abs", passed,
                          "max-abs " + number(m.max_abs) + (passed ? " <= " : " > ") +
                              number(*max_abs_limit)});
    }
    if (min_psnr) {
        const bool passed = m.psnr_db >= *min_psnr;
        checks.push_back({"min-psnr", passed,
                          "min-psnr " + number(m.psnr_db) + (passed ? " >= " : " < ") +
                              number(*min_psnr)});
    }
    const std::size_t nonfinite_a = m.nonfinite_a.nan_pixels + m.nonfinite_a.inf_pixels;
    const std::size_t nonfinite_b = m.nonfinite_b.nan_pixels + m.nonfinite_b.inf_pixels;
    if (!checks.empty() && nonfinite_a + nonfinite_b > 0)
        checks.push_back({"finite", false,
                          "finite: NaN or Inf pixels in A " + std::to_string(nonfinite_a) +
                              ", in B " + std::to_string(nonfinite_b) + " (must be 0)"});
    return checks;
}

std::string formatVerdict(const std::vector<ThresholdCheck>& checks) {
    std::string line;
    for (const ThresholdCheck& check : checks) {
        if (!line.empty()) line += "; ";
        line += (check.passed ? "PASS: " : "FAIL: ") + check.text;
    }
    return line;
}

std::string metricsToJson(const ImageMetrics& m) {
    std::string out = "{";
    bool first = true;
    auto field = [&](const char* name, const std::string& value) {
        out += (first ? "\"" : ", \"") + std::string(name) + "\": " + value;
        first = false;
    };
    auto count = [](std::size_t n) { return std::to_string(n); };
    field("width", std::to_string(m.width));
    field("height", std::to_string(m.height));
    field("surface_pixels", count(m.surface_pixels));
    field("one_sided_pixels", count(m.one_sided_pixels));
    field("has_triangle_ids", m.has_triangle_ids ? "true" : "false");
    field("triangle_mismatch_pixels", count(m.triangle_mismatch_pixels));
    field("coverage_mismatch_share", jsonNumber(m.coverage_mismatch_share));
    field("nonfinite_excluded_pixels", count(m.nonfinite_excluded_pixels));
    field("compared_pixels", count(m.compared_pixels));
    field("max_abs", jsonNumber(m.max_abs));
    field("rmse", jsonNumber(m.rmse));
    field("relative_rmse", jsonNumber(m.relative_rmse));
    field("psnr_db", jsonNumber(m.psnr_db));
    field("tonemap", std::string("\"").append(tonemapName(m.tonemap.tonemap)).append("\""));
    field("exposure", jsonNumber(m.tonemap.exposure));
    field("pixels_over_one_step", count(m.pixels_over_one_step));
    field("nan_pixels_a", count(m.nonfinite_a.nan_pixels));
    field("inf_pixels_a", count(m.nonfinite_a.inf_pixels));
    field("nan_pixels_b", count(m.nonfinite_b.nan_pixels));
    field("inf_pixels_b", count(m.nonfinite_b.inf_pixels));
    field("peak_radiance_b", jsonNumber(m.peak_radiance_b));
    if (m.shadow) {
        const ShadowMetrics& s = *m.shadow;
        field("shadow", "{\"band_px\": " + jsonNumber(s.band_px) +
                            ", \"compared_pixels\": " + count(s.compared_pixels) +
                            ", \"shadowed_pixels_b\": " + count(s.shadowed_pixels_b) +
                            ", \"misclassified_pixels\": " + count(s.misclassified_pixels) +
                            ", \"misclassified_outside_band\": " +
                            count(s.misclassified_outside_band) + "}");
    }
    return out + "}";
}

std::string metricsToJson(const ImageMetrics& m, const std::vector<ThresholdCheck>& checks) {
    std::string out = metricsToJson(m);
    out.pop_back();  // the closing brace
    out += ", \"checks\": [";
    bool all_passed = true;
    for (std::size_t i = 0; i < checks.size(); ++i) {
        // Names and texts are built above from names and numbers: nothing to escape.
        out += (i ? ", " : "") + std::string("{\"name\": \"") + checks[i].name + "\", \"passed\": " +
               (checks[i].passed ? "true" : "false") + ", \"text\": \"" + checks[i].text + "\"}";
        all_passed &= checks[i].passed;
    }
    out += std::string("], \"pass\": ") + (all_passed ? "true" : "false") + "}";
    return out;
}

}  // namespace gbr
