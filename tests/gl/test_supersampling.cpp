// `--samples N` (render/supersample.h): the GL frame rendered at N x the size and box-filtered
// against the CPU reference tracing the same N x N sample positions per pixel
// (ReferenceOptions::samples), with the accuracy suite's tolerances (tests/gl/test_accuracy.cpp).
//
// A resolved pixel mixes N x N samples, so a pixel is comparable only where GL and reference
// see the same triangle at every one of its samples: the per-sample ids come from the same
// frame before resolving (GL) and from a reference of the large image, whose pixel centres are
// the sample positions. The other pixels hold an edge on which rasteriser and ray disagree
// for some sample (the accuracy suite's coverage mismatch, N^2 times per pixel) and are
// excluded, and counted.
//
// The sample positions themselves are checked on coverage: a resolved alpha is the share of a
// pixel's samples that see a surface, so GL and reference must agree on it to within the
// samples whose coverage differs, pixel by pixel. The reference at one sample per pixel, whose
// ray goes through the pixel centre, is the control that shows this check would fail.
#include "support/gl_test_support.h"

#include "render/frame_image.h"

#include "image/metrics.h"
#include "reference/reference_renderer.h"
#include "render/supersample.h"
#include "scene/scene_loader.h"

#include <filesystem>

namespace gbr::test {
namespace {

namespace fs = std::filesystem;

Scene accuracyScene(const std::string& file) {
    auto scene = loadScene(fs::path(GBR_SOURCE_DIR) / "scenes" / "accuracy" / file, {});
    if (!scene) {
        ADD_FAILURE() << scene.error().message;
        return {};
    }
    return std::move(*scene);
}

std::vector<float>& channel(ChannelImage& image, const char* name) {
    for (ImageChannel& c : image.channels)
        if (c.name == name) return c.values;
    ADD_FAILURE() << "no channel " << name;
    static std::vector<float> none;
    return none;
}

// Per output pixel: how many of its samples see a different triangle in GL and reference,
// and how many of them differ in coverage (surface in one, background in the other).
struct SampleAgreement {
    std::vector<int> triangle_differs, coverage_differs;
    std::size_t differing_samples = 0;
};
SampleAgreement compareSamples(const FrameResult& gl_large, const ChannelImage& ref_large, int n) {
    const int width = gl_large.radiance.width / n, height = gl_large.radiance.height / n;
    const ImageChannel* ro = ref_large.find("object.X");
    const ImageChannel* rp = ref_large.find("primitive.X");
    SampleAgreement a;
    a.triangle_differs.assign(std::size_t(width) * height, 0);
    a.coverage_differs.assign(std::size_t(width) * height, 0);
    for (int y = 0; y < height * n; ++y)
        for (int x = 0; x < width * n; ++x) {
            const std::size_t s = std::size_t(y) * width * n + x, p = std::size_t(y / n) * width + x / n;
            const float go = gl_large.object_ids[s], gp = gl_large.primitive_ids[s];
            if (go == ro->values[s] && gp == rp->values[s]) continue;
            ++a.triangle_differs[p];
            ++a.differing_samples;
            a.coverage_differs[p] += (go < 0) != (ro->values[s] < 0);
        }
    return a;
}

void checkScene(const std::string& file, int n) {
    SCOPED_TRACE(file + " with --samples " + std::to_string(n));
    const Scene scene = accuracyScene(file);
    const RenderOptions deferred{.strategy = LightingStrategy::DeferredNaive, .cutoff = 0.0, .write_ids = true};
    const RenderOptions forward{.strategy = LightingStrategy::Forward, .cutoff = 0.0};
    Renderer& renderer = sharedRenderer();

    // The resolved frames, through the code `gbr render --samples N` runs.
    auto gl_deferred = renderSupersampled(renderer, scene, deferred, n);
    ASSERT_TRUE(gl_deferred) << gl_deferred.error().message;
    auto gl_forward = renderSupersampled(renderer, scene, forward, n);
    ASSERT_TRUE(gl_forward) << gl_forward.error().message;
    ASSERT_EQ(gl_deferred->radiance.width, scene.image.width);
    ASSERT_EQ(gl_deferred->radiance.height, scene.image.height);
    auto reference = renderReference(scene, {.cutoff = 0.0, .progress = false, .terms = false, .samples = n});
    ASSERT_TRUE(reference) << reference.error().message;

    // Every sample's triangle: the large frame before resolving, the reference of the large image.
    Scene large = scene;
    large.image = supersampledImage(scene.image, n);
    const FrameResult gl_large = renderOrFail(large, deferred);
    auto ref_large = renderReference(large, {.cutoff = 0.0, .progress = false, .terms = false});
    ASSERT_TRUE(ref_large) << ref_large.error().message;
    const SampleAgreement agree = compareSamples(gl_large, *ref_large, n);

    // The accuracy suite's bound is 0.5% of the pixels for coverage mismatch (test_accuracy.cpp,
    // kUntexturedBounds); per sample here, measured on the large image.
    const std::size_t samples = std::size_t(large.image.width) * large.image.height;
    EXPECT_LE(double(agree.differing_samples) / double(samples), 0.005);

    // Coverage: resolved alpha agrees to within the samples whose coverage differs. 1e-6 is
    // float rounding of a mean of at most 16 values in [0, 1].
    const ImageChannel* ref_alpha = reference->find("A");
    std::size_t partial = 0;
    for (std::size_t p = 0; p < agree.coverage_differs.size(); ++p) {
        const double a = gl_deferred->radiance.pixels[p * 4 + 3];
        partial += a > 0.0 && a < 1.0;
        EXPECT_LE(std::abs(a - ref_alpha->values[p]), agree.coverage_differs[p] / double(n * n) + 1e-6)
            << "pixel " << p % std::size_t(scene.image.width) << ", " << p / std::size_t(scene.image.width);
    }
    EXPECT_GT(partial, 100u) << "the scene must have anti-aliased edges for this to measure anything";

    // The control: the one-sample reference puts its ray at the pixel centre, which no sample
    // of an even N is at, and which an odd N averages with others: its alpha is 0 or 1 where
    // GL's is partial, so it is off by far more than the differing samples allow.
    auto centre_only = renderReference(scene, {.cutoff = 0.0, .progress = false, .terms = false});
    ASSERT_TRUE(centre_only);
    double allowed = 0.0, control = 0.0;
    for (std::size_t p = 0; p < agree.coverage_differs.size(); ++p) {
        allowed += agree.coverage_differs[p] / double(n * n);
        control += std::abs(gl_deferred->radiance.pixels[p * 4 + 3] - centre_only->find("A")->values[p]);
    }
    EXPECT_GT(control, 5.0 * allowed + 10.0) << "the check above would not see misplaced samples";

    // Shading, over the pixels where every sample sees the same triangle in both, with the
    // accuracy suite's untextured bounds (relative RMSE 1e-5, worst pixel 1e-4 of the peak:
    // float against double on the same equations; a mean of samples adds no error beyond
    // that of its terms).
    std::size_t excluded = 0;
    for (const auto& [name, frame] : {std::pair<const char*, const FrameResult*>{"deferred-naive", &*gl_deferred},
                                      {"forward", &*gl_forward}}) {
        SCOPED_TRACE(name);
        FrameResult with_ids = *frame;
        with_ids.object_ids = gl_deferred->object_ids;
        with_ids.primitive_ids = gl_deferred->primitive_ids;
        EXPECT_FALSE(with_ids.object_ids.empty()) << "the comparison needs the frame's triangle ids";
        ChannelImage a = frameChannels(with_ids);
        ChannelImage b = *reference;
        std::vector<float>& oa = channel(a, "object.X");
        std::vector<float>& ob = channel(b, "object.X");
        excluded = 0;
        for (std::size_t p = 0; p < oa.size(); ++p)
            if (agree.triangle_differs[p] > 0) {
                oa[p] = ob[p] = -1.0f;
                ++excluded;
            }
        auto m = compareImages(a, b, {.label_a = "gl", .label_b = "reference"});
        ASSERT_TRUE(m) << m.error().message;
        std::printf("[samples] %-16s N=%d %-14s %-6s rel_rmse %.3e  max/peak %.3e  compared %zu  "
                    "excluded %zu  partial-coverage pixels %zu\n",
                    file.c_str(), n, name, backendUnderTestName().c_str(), m->relative_rmse,
                    m->max_abs / m->peak_radiance_b, m->compared_pixels, excluded, partial);
        EXPECT_GT(m->compared_pixels, oa.size() / 2);
        EXPECT_LE(m->relative_rmse, 1e-5);
        EXPECT_LE(m->max_abs, 1e-4 * m->peak_radiance_b);
        EXPECT_EQ(m->nonfinite_a.nan_pixels + m->nonfinite_a.inf_pixels, 0u);
    }
    // A pixel is excluded when any of its N^2 samples differs: at most N^2 per differing sample.
    EXPECT_LE(excluded, agree.differing_samples);
}

TEST(Supersampling, MatchesTheSupersampledReferenceDirectional) {
    checkScene("directional.json", 2);
    checkScene("directional.json", 3);
}

TEST(Supersampling, MatchesTheSupersampledReferenceSpot) { checkScene("spot.json", 4); }

// The resolve itself on data: a 2x2 block average, ids from sample (1, 1).
TEST(Supersampling, ResolveAveragesColourAndTakesIdsFromTheCentreSample) {
    FrameResult large;
    large.radiance.width = 4;
    large.radiance.height = 2;
    large.radiance.pixels.resize(4 * 2 * 4);
    large.object_ids.resize(8);
    large.primitive_ids.resize(8);
    for (int i = 0; i < 8; ++i) {
        for (int c = 0; c < 4; ++c) large.radiance.pixels[std::size_t(i * 4 + c)] = float(i + c);
        large.object_ids[std::size_t(i)] = float(10 + i);
        large.primitive_ids[std::size_t(i)] = float(20 + i);
    }
    const FrameResult out = resolveSupersampled(large, 2);
    ASSERT_EQ(out.radiance.width, 2);
    ASSERT_EQ(out.radiance.height, 1);
    // Pixel 0 holds samples 0, 1, 4, 5; pixel 1 holds 2, 3, 6, 7.
    EXPECT_FLOAT_EQ(out.radiance.pixels[0], (0 + 1 + 4 + 5) / 4.0f);
    EXPECT_FLOAT_EQ(out.radiance.pixels[4 + 3], (2 + 3 + 6 + 7) / 4.0f + 3.0f);
    EXPECT_EQ(out.object_ids, (std::vector<float>{15, 17}));  // sample (1, 1) of each block
    EXPECT_EQ(out.primitive_ids, (std::vector<float>{25, 27}));
    EXPECT_EQ(out.covered_pixels, 2u);
}

TEST(Supersampling, LimitsAreClearErrors) {
    EXPECT_TRUE(checkSamples(1, 16384, 16384));
    EXPECT_TRUE(checkSamples(16, 1024, 1024));
    auto too_large = checkSamples(3, 8000, 100);
    ASSERT_FALSE(too_large);
    EXPECT_EQ(too_large.error().code, ExitCode::BadInput);
    EXPECT_EQ(too_large.error().message,
              "--samples 3: renders 8000x100 at 24000x300, beyond the side limit of 16384; use "
              "fewer samples or a smaller --size");
    EXPECT_FALSE(checkSamples(0, 10, 10));
    EXPECT_FALSE(checkSamples(17, 10, 10));
    Scene s = emptyScene(10, 10);
    auto refused = ReferenceRenderer::make(s, {.samples = 0});
    EXPECT_FALSE(refused);
}

}  // namespace
}  // namespace gbr::test
