// The stress suite: hostile scenes (tests/stress/stress_scenes.h) rendered by GL
// with deferred-naive on both G-buffer layouts, with forward and volumes, and by the CPU reference
// (all with --cutoff 0). For every scene and every GL image:
//   - no NaN or Inf anywhere: radiance (R, G, B, A), and the dump's decoded G-buffer and
//     lighting terms (SPEC 4.3: "no output pixel is ever NaN or Inf");
//   - relative RMSE against the reference over the pixels where both see the same triangle
//     within the scene's bound, and the share of pixels whose visible triangle differs
//     within its coverage bound.
// Each bound carries its reason beside it. Every run prints one "[stress] ..." line: those
// are the numbers of docs/accuracy.md, "Stress suite".
//
// The placed copies of the base scene (translated, scaled, distant) are also held to SPEC
// 4.3's "within 2x the error of the same scene at the origin seen from nearby".
#include "stress_scenes.h"

#include "image/metrics.h"
#include "reference/reference_renderer.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace gbr::test::stress {
namespace {

struct Bound {
    double value;
    const char* reason;
};

// The bounds of SPEC 4: relative RMSE 1e-5 where float rounding is
// all that separates GL from the reference, 1e-4 where a written reason applies.
//
// Full layout and forward: float (unit roundoff 6e-8) against double through ~50 dependent
// operations per pixel and light, and pow(x, shininess <= 64) multiplying the relative error
// of x: a few 1e-7 on typical pixels, up to 1e-6 on highlights (docs/accuracy.md measures
// 2e-7 to 8e-7 on the scene files).
constexpr Bound kFloatRounding{1e-5, "float against double: ~50 rounded operations per light, pow(x, 64)"};

// Compact layout (no scene here has a metallicRoughness texture, so C_dif keeps 16 bits per
// channel): C_dif in 16-bit sRGB (relative error at most 2.4 x 0.5/65535 / s = 1.8e-5 / s for
// the sRGB value s), the normal in 2 x 16-bit octahedral (4.3e-5 rad at worst, which
// pow(r.v, 64) turns into ~1e-4 relative on the flank of a highlight) and the position from
// the float depth (which holds d to 6e-8 relative: 6e-8 d along the ray, 4e-7 m here).
// Measured 1.5e-6 to 2.2e-5.
constexpr Bound kCompactQuantised{1e-4, "16-bit sRGB albedo, 16-bit octahedral normal under pow(r.v, 64)"};

// The compact layout reconstructs positions from the float depth, which holds the view
// distance to 6e-8 relative: its error grows with the camera's distance, not the scene's
// size (the full layout stores shading-space positions and does not see this).
constexpr const char* kFromDepth = "the depth's precision is relative to the eye's distance, not the scene's size";

constexpr Bound kCoverage{0.01, "rasteriser against ray coverage at edges: a pixel centre within a snapping step "
                                "(1/256 px) of an edge, or on a shared edge where either triangle is right"};

struct StressCase {
    const char* name;
    std::function<Scene()> scene;
    Bound full = kFloatRounding;
    Bound compact = kCompactQuantised;
    Bound coverage = kCoverage;
    // Placed copies of the base scene: also within 2x of the base scene's error (the compact
    // layout too, unless compact_from_depth says why not).
    bool compare_with_origin = false;
    const char* compact_from_depth = nullptr;
};

// What CTest's test names show for a case (GoogleTest would print its bytes).
void PrintTo(const StressCase& c, std::ostream* out) { *out << c.name; }

struct GlRun {
    std::string label;  // "deferred-naive/full", "forward", ...
    ImageMetrics metrics;
    std::size_t nonfinite_outputs = 0;  // NaN/Inf in radiance or dump channels
};

ChannelImage toChannels(const FrameResult& frame, const FrameResult& ids) {
    ChannelImage out;
    out.width = frame.radiance.width;
    out.height = frame.radiance.height;
    const std::size_t n = std::size_t(out.width) * out.height;
    for (const char* c : {"R", "G", "B", "A"}) out.channels.push_back({c, std::vector<float>(n)});
    for (std::size_t p = 0; p < n; ++p)
        for (int c = 0; c < 4; ++c) out.channels[c].values[p] = frame.radiance.pixels[p * 4 + c];
    if (ids.object_ids.size() == n && ids.primitive_ids.size() == n) {
        out.channels.push_back({"object.X", ids.object_ids});
        out.channels.push_back({"primitive.X", ids.primitive_ids});
    }
    return out;
}

std::size_t countNonFinite(const std::vector<float>& values, int skip_channel = -1) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (int(i % 4) != skip_channel && !std::isfinite(values[i])) ++n;
    return n;
}

// NaN or Inf in anything the frame hands out. The decoded position's w is the view depth,
// +inf on background by SPEC 7's contract, so only its surface pixels are checked.
std::size_t nonFiniteOutputs(const FrameResult& frame) {
    std::size_t n = countNonFinite(frame.radiance.pixels);
    if (!frame.dump) return n;
    const DumpBuffers& d = *frame.dump;
    n += countNonFinite(d.world_position, 3);
    for (std::size_t p = 0; p + 3 < d.world_position.size(); p += 4)
        if (frame.radiance.pixels[p + 3] > 0.0f && !std::isfinite(d.world_position[p + 3])) ++n;
    for (const std::vector<float>* v : {&d.world_normal, &d.albedo, &d.ambient, &d.diffuse, &d.specular,
                                        &d.emission, &d.light_count})
        n += countNonFinite(*v);
    return n;
}

ChannelImage referenceOf(const Scene& scene) {
    auto image = renderReference(scene, {.cutoff = 0.0, .threads = 2, .progress = false, .terms = false, .ids = true});
    if (!image) {
        ADD_FAILURE() << image.error().message;
        return {};
    }
    return std::move(*image);
}

std::size_t referenceNonFinite(const ChannelImage& reference) {
    std::size_t n = 0;
    for (int c = 0; c < 4 && c < int(reference.channels.size()); ++c)
        for (float v : reference.channels[std::size_t(c)].values) n += !std::isfinite(v);
    return n;
}

// With GBR_STRESS_IMAGES=DIR set, every image is also written to DIR as NAME-LABEL.png
// (exposure 1, clamp), for looking at what a bound is about.
void saveIfAsked(const std::string& name, const ChannelImage& image) {
    const char* dir = std::getenv("GBR_STRESS_IMAGES");
    if (!dir || image.channels.size() < 4) return;
    ImageRGBA rgba{image.width, image.height, std::vector<float>(std::size_t(image.width) * image.height * 4)};
    for (std::size_t p = 0; p < rgba.pixels.size() / 4; ++p)
        for (int c = 0; c < 4; ++c) rgba.pixels[p * 4 + c] = image.channels[std::size_t(c)].values[p];
    std::string file = name;
    for (char& ch : file)
        if (ch == '/') ch = '-';
    if (auto ok = writePng(std::filesystem::path(dir) / (file + ".png"), rgba, {}); !ok)
        ADD_FAILURE() << ok.error().message;
}

const GBufferLayoutKind kLayouts[] = {GBufferLayoutKind::Full, GBufferLayoutKind::Compact};

// Every GL image of `scene` against its reference.
std::vector<GlRun> measure(const char* scene_name, const Scene& scene, const ChannelImage& reference) {
    saveIfAsked(std::string(scene_name) + "-reference", reference);
    std::vector<GlRun> runs;
    auto compare = [&](std::string label, const FrameResult& frame, const FrameResult& ids) {
        auto metrics = compareImages(toChannels(frame, ids), reference, {.label_a = "gl", .label_b = "reference"});
        if (!metrics) {
            ADD_FAILURE() << metrics.error().message;
            return;
        }
        saveIfAsked(std::string(scene_name) + "-" + label, toChannels(frame, ids));
        runs.push_back({std::move(label), *metrics, nonFiniteOutputs(frame)});
    };
    std::vector<FrameResult> deferred;
    for (GBufferLayoutKind layout : kLayouts) {
        // A dump: the ids for coverage, and the decoded G-buffer and terms checked for NaN/Inf.
        deferred.push_back(renderOrFail(scene, {.strategy = LightingStrategy::DeferredNaive, .gbuffer = layout,
                                                .cutoff = 0.0, .dump = true}));
        compare(std::string("deferred-naive/") + gbufferLayoutName(layout), deferred.back(), deferred.back());
    }
    const FrameResult forward = renderOrFail(scene, {.strategy = LightingStrategy::Forward, .cutoff = 0.0});
    compare("forward", forward, deferred.front());  // same rasterisation: the G-buffer's ids
    // Light volumes on the full layout: lights with a range get finite proxies, far from the
    // origin and at every scale; those without are unbounded at cutoff 0 (fullscreen).
    const FrameResult volumes =
        renderOrFail(scene, {.strategy = LightingStrategy::Volumes, .cutoff = 0.0, .dump = true});
    compare("volumes", volumes, volumes);
    return runs;
}

void print(const char* scene, const GlRun& r) {
    const ImageMetrics& m = r.metrics;
    std::printf("[stress] %-22s %-7s %-22s rel_rmse %.3e  max/peak %.3e  peak %.3g  coverage %.3f%%  "
                "psnr %.1f  over1 %zu  compared %zu\n",
                scene, backendUnderTestName().c_str(), r.label.c_str(), m.relative_rmse,
                m.peak_radiance_b > 0 ? m.max_abs / m.peak_radiance_b : 0.0, m.peak_radiance_b,
                100.0 * m.coverage_mismatch_share, m.psnr_db, m.pixels_over_one_step, m.compared_pixels);
    std::fflush(stdout);
}

bool isCompact(const GlRun& r) { return r.label.find("compact") != std::string::npos; }

// The base scene's errors, per run label, measured once per process.
const std::map<std::string, double>& originErrors() {
    static const std::map<std::string, double> errors = [] {
        std::map<std::string, double> out;
        const Scene scene = baseScene();
        for (const GlRun& r : measure("origin", scene, referenceOf(scene))) out[r.label] = r.metrics.relative_rmse;
        return out;
    }();
    return errors;
}

class Stress : public ::testing::TestWithParam<StressCase> {};

TEST_P(Stress, FiniteAndWithinItsBounds) {
    const StressCase& c = GetParam();
    const Scene scene = c.scene();
    const ChannelImage reference = referenceOf(scene);
    ASSERT_FALSE(reference.channels.empty());
    EXPECT_EQ(referenceNonFinite(reference), 0u) << "reference";
    for (const GlRun& r : measure(c.name, scene, reference)) {
        print(c.name, r);
        SCOPED_TRACE(std::string(c.name) + " " + r.label);
        const ImageMetrics& m = r.metrics;
        EXPECT_EQ(r.nonfinite_outputs, 0u) << "NaN or Inf in a GL output";
        EXPECT_EQ(m.nonfinite_excluded_pixels, 0u);
        ASSERT_GT(m.compared_pixels, 0u);
        const Bound& bound = isCompact(r) ? c.compact : c.full;
        EXPECT_LE(m.relative_rmse, bound.value) << bound.reason;
        EXPECT_LE(m.coverage_mismatch_share, c.coverage.value) << c.coverage.reason;
        if (c.compare_with_origin && !(isCompact(r) && c.compact_from_depth)) {
            const double origin = originErrors().at(r.label);
            // SPEC 4.3: a scene moved far away, scaled or seen from far through a long lens
            // keeps the error of the same scene at the origin, to a factor of 2.
            EXPECT_LE(m.relative_rmse, 2.0 * origin) << "the scene at the origin: " << origin;
        }
    }
}

Placement translated(double by) { return {.offset = glm::dvec3(by, 0.5 * by, -0.75 * by)}; }

// The hit point of this pixel carries a light (lightOnSurfaceScene).
constexpr int kHitPixelX = 30, kHitPixelY = 40;

const StressCase kCases[] = {
    {.name = "origin", .scene = [] { return baseScene(); }},
    {.name = "translated_1e4", .scene = [] { return baseScene(translated(1e4)); }, .compare_with_origin = true},
    {.name = "translated_1e5", .scene = [] { return baseScene(translated(1e5)); }, .compare_with_origin = true},
    {.name = "translated_1e6", .scene = [] { return baseScene(translated(1e6)); }, .compare_with_origin = true},
    {.name = "translated_1e7", .scene = [] { return baseScene(translated(1e7)); }, .compare_with_origin = true},
    {.name = "scaled_1e-4", .scene = [] { return baseScene({.scale = 1e-4}); }, .compare_with_origin = true},
    {.name = "scaled_1e4", .scene = [] { return baseScene({.scale = 1e4}); }, .compare_with_origin = true},
    // Compact: 2.4e-5 m along the ray at 400 m, and one pixel on the spot's cone edge that
    // changes sides (4e-2 of the peak there; measured 2.4e-3 over the image).
    {.name = "distant_1e2", .scene = [] { return baseScene({.distance = 1e2}); },
     .compact = {1e-2, "positions from depth: 2.4e-5 m at 400 m, one spot-edge pixel flips"},
     .compare_with_origin = true, .compact_from_depth = kFromDepth},
    // Compact: 2.4e-4 m at 4e3 m, 6e-5 of the 4 m scene (measured 5.4e-5).
    {.name = "distant_1e3", .scene = [] { return baseScene({.distance = 1e3}); },
     .compact = {1e-3, "positions from depth: 2.4e-4 m at 4e3 m, 6e-5 of the scene"},
     .compare_with_origin = true, .compact_from_depth = kFromDepth},
    // Compact: 2.4e-3 m at 4e4 m in a 4 m scene whose spot edge and 1/d^2 move with it
    // (measured 3.2e-2).
    {.name = "distant_1e4", .scene = [] { return baseScene({.distance = 1e4}); },
     .compact = {5e-2, "positions from depth: 6e-8 x 4e4 m = 2.4e-3 m along the ray in a 4 m scene"},
     .compare_with_origin = true, .compact_from_depth = kFromDepth},
    {.name = "depth_layers", .scene = depthLayersScene},
    {.name = "shininess_0", .scene = [] { return shininessScene(0.0, 60.0); }},
    {.name = "shininess_1e4", .scene = [] { return shininessScene(1e4, 3.0); },
     // Compact: the octahedral normal's 4.3e-5 rad (twice that for the reflected vector)
     // under pow(x, 1e4): e theta 9e-5, up to 1e-2 on the flank (theta ~ 0.03), RMS 9.3e-4.
     .compact = {3e-3, "pow(x, 1e4) on a 16-bit octahedral normal: e theta 9e-5 relative"}},
    {.name = "shininess_1e6", .scene = [] { return shininessScene(1e6, 0.3); },
     // x^e is off by e times the absolute rounding of x = 1 - v: v = |r - v_eye|^2 / 2 of two
     // float unit vectors is good to ~1e-7 theta (theta the angle to the mirror direction),
     // so the relative error is e theta 1e-7, up to 3e-4 on the flank of a 1e6 highlight
     // (theta ~ 3e-3): the case "pow(x, 1e4) amplifies the rounding of x", 100x over.
     .full = {1e-4, "pow(x, 1e6) amplifies the rounding of x = 1 - r.v: e theta 1e-7 relative"},
     // The same with the octahedral normal (9e-5 rad for the reflected vector): e x theta x
     // 9e-5 is 0.3 on the flank (theta ~ 3e-3; measured RMS 9.4e-3).
     .compact = {3e-2, "pow(x, 1e6) on a 16-bit octahedral normal: e theta 9e-5 relative"}},
    {.name = "spot_90_exp_0", .scene = [] { return spotScene(90.0, 0.0, 100.0); }},
    {.name = "spot_90_exp_1e4", .scene = [] { return spotScene(90.0, 1e4, 3.0); }},
    {.name = "spot_0.001_exp_0", .scene = [] { return spotScene(0.001, 0.0, 0.003); }},
    {.name = "spot_0.001_exp_1e4", .scene = [] { return spotScene(0.001, 1e4, 0.003); }},
    {.name = "light_on_surface", .scene = [] { return lightOnSurfaceScene(kHitPixelX, kHitPixelY); }},
    // Compact: the octahedral normal is good to 3e-5 rad, so dot(L - p, n) of the light in the
    // floor's plane is off by d x 3e-5, past the 1e-6 in-the-plane gate from d = 0.03 m on: the
    // gate flips on some pixels and lets a highlight with no falloff (k_s I / d^2) through
    // (measured 1.16e-2). The full layout decides as the reference (1.2e-7).
    {.name = "light_on_surface_shininess_0", .scene = [] { return lightOnSurfaceScene(kHitPixelX, kHitPixelY, 0.0); },
     .compact = {3e-2, "a 16-bit octahedral normal cannot tell a light in the surface's plane: d x 3e-5 > 1e-6"}},
    {.name = "intensity_1e-30", .scene = [] { return intensityScene(1e-30); }},
    {.name = "intensity_1e20", .scene = [] { return intensityScene(1e20); }},
    {.name = "intensity_1e38", .scene = [] { return intensityScene(1e38); }},
    {.name = "65536_lights", .scene = manyLightsOnePixelScene,
     // Each of 65536 float additions rounds by up to 6e-8 of the running sum: a random walk
     // of sqrt(65536) x 6e-8 = 1.5e-5 (the case "float sum of 65536 terms").
     .full = {1e-4, "a float sum of 65536 terms: sqrt(65536) x 6e-8 = 1.5e-5 as a random walk"},
     .coverage = {0.02, "32x18 pixels: one edge pixel of its ~290 surface pixels is 0.34%"}},
    {.name = "grazing_plane", .scene = grazingPlaneScene,
     // The floor is two triangles whose corners lie 1e5 m from the eye: their float view-space
     // coordinates are rounded by up to 4e-3 m, and the rasteriser interpolates every pixel's
     // position from them (measured: 5e-4 m off the exact hit point 4 m from the camera,
     // 2.5e-5 m off the plane). A limit of the input's huge triangles, not of the shading.
     .full = {1e-4, "positions interpolated from float corners 1e5 m away (5e-4 m off at 4 m)"}},
    {.name = "bad_normals", .scene = badNormalsScene},
};

std::string caseName(const ::testing::TestParamInfo<StressCase>& info) {
    std::string name = info.param.name;
    for (char& ch : name)
        if (ch == '.' || ch == '-') ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Stress, ::testing::ValuesIn(kCases), caseName);

}  // namespace
}  // namespace gbr::test::stress
