#include "image/metrics.h"

#include "image/channel_names.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace gbr {
namespace {

// One channel seen through a stride, so ImageRGBA (interleaved) and ChannelImage (planar)
// share the comparison loop without copies.
struct Plane {
    const float* data = nullptr;
    std::size_t stride = 1;
    explicit operator bool() const { return data != nullptr; }
    float operator[](std::size_t i) const { return data[i * stride]; }
};

struct View {
    int width = 0;
    int height = 0;
    Plane r, g, b, a, object, primitive, shadowed;

    bool seesSurface(std::size_t i) const {
        if (object) return object[i] >= 0.0f;
        if (a) return a[i] > 0.0f;
        return true;
    }
    bool finiteRGB(std::size_t i) const {
        return std::isfinite(r[i]) && std::isfinite(g[i]) && std::isfinite(b[i]);
    }
};

View viewOf(const ImageRGBA& image) {
    const float* p = image.pixels.data();
    return {image.width, image.height, {p, 4}, {p + 1, 4}, {p + 2, 4}, {p + 3, 4}, {}, {}, {}};
}

Result<View> viewOf(const ChannelImage& image, const std::string& label) {
    auto plane = [&](const char* name) -> Plane {
        const ImageChannel* channel = image.find(name);
        return channel ? Plane{channel->values.data(), 1} : Plane{};
    };
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    for (const ImageChannel& channel : image.channels)
        if (channel.values.size() != count)
            return badInput(label + ": channel " + channel.name + " holds " +
                            std::to_string(channel.values.size()) + " values, expected " +
                            std::to_string(count));
    View view{image.width, image.height, plane("R"), plane("G"), plane("B"),
              plane("A"), plane(kObjectChannel), plane(kPrimitiveChannel),
              plane(kShadowedChannel)};
    for (auto [p, name] : {std::pair{view.r, "R"}, {view.g, "G"}, {view.b, "B"}})
        if (!p) return badInput(label + ": has no " + std::string(name) + " channel to compare");
    return view;
}

NonFiniteCounts countNonFinite(const View& v) {
    NonFiniteCounts counts;
    const std::size_t n = std::size_t(v.width) * v.height;
    for (std::size_t i = 0; i < n; ++i) {
        bool nan = false, inf = false;
        for (const Plane* p : {&v.r, &v.g, &v.b, &v.a}) {
            if (!*p) continue;
            float x = (*p)[i];
            nan = nan || std::isnan(x);
            inf = inf || std::isinf(x);
        }
        if (nan) ++counts.nan_pixels;
        else if (inf) ++counts.inf_pixels;
    }
    return counts;
}

// Whether pixel (x, y), misclassified, lies within R of B's shadow boundary: some pixel within
// R (centre to centre) sees a surface in B with another count than (x, y) has in B. Only the
// misclassified pixels are looked at, so a wide band costs (2R + 1)^2 per such pixel only.
bool inShadowBand(const View& b, int x, int y, double radius) {
    const std::size_t i = std::size_t(y) * b.width + x;
    const float own = b.shadowed[i];
    const int reach = int(std::floor(radius));
    for (int dy = -reach; dy <= reach; ++dy) {
        const int qy = y + dy;
        if (qy < 0 || qy >= b.height) continue;
        for (int dx = -reach; dx <= reach; ++dx) {
            const int qx = x + dx;
            if (qx < 0 || qx >= b.width || double(dx) * dx + double(dy) * dy > radius * radius)
                continue;
            const std::size_t q = std::size_t(qy) * b.width + qx;
            if (b.seesSurface(q) && b.shadowed[q] != own) return true;
        }
    }
    return false;
}

Result<ImageMetrics> compareViews(const View& a, const View& b, const MetricsOptions& options) {
    if (a.width != b.width || a.height != b.height)
        return badInput("cannot compare images of different sizes: " + options.label_a + " is " +
                        std::to_string(a.width) + "x" + std::to_string(a.height) + ", " +
                        options.label_b + " is " + std::to_string(b.width) + "x" +
                        std::to_string(b.height));
    ImageMetrics m;
    m.width = a.width;
    m.height = a.height;
    m.tonemap = options.tonemap;
    m.has_triangle_ids = a.object && a.primitive && b.object && b.primitive;
    m.nonfinite_a = countNonFinite(a);
    m.nonfinite_b = countNonFinite(b);
    if (a.shadowed && b.shadowed) m.shadow = ShadowMetrics{options.shadow_band_px, 0, 0, 0, 0};

    double sum_d2 = 0.0, sum_b2 = 0.0, sum_q2 = 0.0;
    const std::size_t n = std::size_t(a.width) * a.height;
    for (std::size_t i = 0; i < n; ++i) {
        const bool sa = a.seesSurface(i), sb = b.seesSurface(i);
        if (sa != sb) {
            ++m.one_sided_pixels;
            continue;
        }
        if (!sa) continue;
        ++m.surface_pixels;
        if (m.has_triangle_ids &&
            (a.object[i] != b.object[i] || a.primitive[i] != b.primitive[i])) {
            ++m.triangle_mismatch_pixels;
            continue;
        }
        if (m.shadow) {
            ShadowMetrics& s = *m.shadow;
            ++s.compared_pixels;
            if (b.shadowed[i] > 0.0f) ++s.shadowed_pixels_b;
            if (a.shadowed[i] != b.shadowed[i]) {
                ++s.misclassified_pixels;
                const int x = int(i % std::size_t(a.width)), y = int(i / std::size_t(a.width));
                if (!inShadowBand(b, x, y, s.band_px)) ++s.misclassified_outside_band;
            }
        }
        if (!a.finiteRGB(i) || !b.finiteRGB(i)) {
            ++m.nonfinite_excluded_pixels;
            continue;
        }
        ++m.compared_pixels;
        bool over = false;
        const float va[3] = {a.r[i], a.g[i], a.b[i]};
        const float vb[3] = {b.r[i], b.g[i], b.b[i]};
        for (int c = 0; c < 3; ++c) {
            const double d = double(va[c]) - double(vb[c]);
            m.max_abs = std::max(m.max_abs, std::abs(d));
            sum_d2 += d * d;
            sum_b2 += double(vb[c]) * vb[c];
            m.peak_radiance_b = std::max(m.peak_radiance_b, double(vb[c]));
            const int q = int(encodeDisplay8(va[c], options.tonemap)) -
                          int(encodeDisplay8(vb[c], options.tonemap));
            sum_q2 += double(q) * q;
            over = over || std::abs(q) > 1;
        }
        if (over) ++m.pixels_over_one_step;
    }

    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (m.compared_pixels > 0) {
        const double samples = 3.0 * double(m.compared_pixels);
        m.rmse = std::sqrt(sum_d2 / samples);
        const double rms_b = std::sqrt(sum_b2 / samples);
        m.relative_rmse = rms_b > 0.0 ? m.rmse / rms_b : (m.rmse == 0.0 ? 0.0 : kInf);
        const double mse8 = sum_q2 / samples;
        m.psnr_db = mse8 > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse8) : kInf;
    } else {
        m.psnr_db = kInf;  // nothing compared, nothing differs
    }
    const std::size_t either = m.surface_pixels + m.one_sided_pixels;
    if (m.has_triangle_ids && either > 0)
        m.coverage_mismatch_share =
            double(m.one_sided_pixels + m.triangle_mismatch_pixels) / double(either);
    return m;
}

}  // namespace

Result<ImageMetrics> compareImages(const ChannelImage& a, const ChannelImage& b,
                                   const MetricsOptions& options) {
    auto va = viewOf(a, options.label_a);
    if (!va) return std::unexpected(va.error());
    auto vb = viewOf(b, options.label_b);
    if (!vb) return std::unexpected(vb.error());
    return compareViews(*va, *vb, options);
}

Result<ImageMetrics> compareImages(const ImageRGBA& a, const ImageRGBA& b,
                                   const MetricsOptions& options) {
    for (auto [image, label] : {std::pair{&a, &options.label_a}, {&b, &options.label_b}})
        if (image->pixels.size() != std::size_t(image->width) * std::size_t(image->height) * 4)
            return badInput(*label + ": pixel buffer does not match its size");
    return compareViews(viewOf(a), viewOf(b), options);
}

bool exceedsThresholds(const ImageMetrics& metrics, std::optional<double> max_abs_limit,
                       std::optional<double> min_psnr) {
    for (const ThresholdCheck& check : checkThresholds(metrics, max_abs_limit, min_psnr))
        if (!check.passed) return true;
    return false;
}

}  // namespace gbr
