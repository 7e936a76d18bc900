// The passes of a frame that ends on the GPU (gbr view): the tonemap pass against the CPU
// encoding `gbr render` writes PNGs with (image/tonemap.cpp), each debug view against the
// dump's channels after the mapping of docs/viewer.md (computed here on the CPU by
// support/display_mapping_reference.h), resized frames against fresh ones, and the shape of
// the graph (no readback; the decode pass and the terms only for the views that show them).
// Headless: the display target is captured without a window (DisplayOutput::to_window off).
//
// Tolerances, and why:
// - Tonemap: the GPU encodes float radiance in float (pow, divisions), the CPU in double.
//   Both then round 255 v to the nearest integer, so they can disagree by one code value
//   where 255 v lies within float rounding (~1e-7 relative, ~3e-5 absolute near 255) of a
//   half-integer: at most 1 code value, and on a small share of pixels (measured: see the
//   printed counts; asserted below 1%).
// - Debug views: the same argument for their float mappings (log2, divisions, the sRGB
//   pow): at most 1 code value. No share is asserted: 0.5 N + 0.5 puts every zero normal
//   component (the floor's x and z) exactly on the tie 127.5, which a float error of 1e-8 in
//   N sends either way, so a third of the normals view may be one code value off.
#include "support/display_mapping_reference.h"
#include "support/gl_test_support.h"

#include "frame/scene_box.h"
#include "util/light_kinds.h"
#include "scene/scene_loader.h"
#include "viewer/viewer_state.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstdio>

namespace gbr::test {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 90;

Scene showcase(int width = kWidth, int height = kHeight) {
    Scene s = builtinShowcaseScene();
    s.image.width = width;
    s.image.height = height;
    return s;
}

DisplayOutput displayOf(const Scene& scene, DisplayView view) {
    return {.view = view,
            .mapping = displayMappingFor(sceneBox(scene), scene.camera, scene.lights.size()),
            .to_window = false,
            .capture = true};
}

// One frame of the uploaded scene presented into the display target and captured.
FrameResult displayFrame(const Scene& scene, DisplayView view, RenderOptions options = {}) {
    options.display = displayOf(scene, view);
    options.dump = displayViewNeedsGBuffer(view);
    auto frame = sharedRenderer().renderFrame(frameInputOf(scene), options);
    if (!frame) {
        ADD_FAILURE() << frame.error().message;
        return {};
    }
    EXPECT_EQ(frame->display.width, scene.image.width);
    EXPECT_EQ(frame->display.height, scene.image.height);
    return std::move(*frame);
}

Rgb8 displayPixel(const ImageRGBA8& image, std::size_t i) {
    return {image.pixels[4 * i], image.pixels[4 * i + 1], image.pixels[4 * i + 2]};
}

// The GPU's final image against encodeDisplay8 of the same frame's radiance.
DisplayDifference compareWithCpuEncoding(const Scene& scene, const FrameResult& linear, const FrameResult& shown) {
    DisplayDifference d;
    const ToneMapping encoding{scene.image.tonemap, scene.image.exposure};
    const int w = scene.image.width;
    for (std::size_t i = 0; i < std::size_t(w) * scene.image.height; ++i) {
        const float* p = &linear.radiance.pixels[4 * i];
        const Rgb8 want{encodeDisplay8(p[0], encoding), encodeDisplay8(p[1], encoding), encodeDisplay8(p[2], encoding)};
        addPixel(d, int(i % w), int(i / w), displayPixel(shown.display, i), want, 1);
    }
    return d;
}

std::size_t onePercent(const Scene& s) { return std::size_t(s.image.width) * s.image.height / 100; }

TEST(TonemapPass, EncodesTheShowcaseLikeThePngWriterForEveryOperatorAndExposure) {
    Scene scene = showcase();
    for (Tonemap tonemap : {Tonemap::Clamp, Tonemap::Reinhard, Tonemap::Aces})
        for (double exposure : {1.0, 0.3, 3.7}) {
            scene.image.tonemap = tonemap;
            scene.image.exposure = exposure;
            const FrameResult linear = renderOrFail(scene);
            const FrameResult shown = displayFrame(scene, DisplayView::Final);
            const DisplayDifference d = compareWithCpuEncoding(scene, linear, shown);
            std::size_t differing = 0;
            for (std::size_t i = 0; i < shown.display.pixels.size(); i += 4)
                for (int c = 0; c < 3; ++c) {
                    const int want = encodeDisplay8(linear.radiance.pixels[i + std::size_t(c)], {tonemap, exposure});
                    differing += shown.display.pixels[i + std::size_t(c)] != want;
                }
            std::printf("tonemap %d exposure %.1f: %zu of %zu channels one code value off\n", int(tonemap), exposure,
                        differing, shown.display.pixels.size() / 4 * 3);
            EXPECT_EQ(d.pixels_over, 0u) << d.first;
            EXPECT_LE(differing, onePercent(scene) * 3);
        }
}

// One emissive square per value, seen from above through an orthographic camera, no lights:
// the radiance of each square is its emission, from 1e-5 to 3e38 and the values where the
// curves change form (the sRGB knee, ACES's crossing of 1 at 7.24, 8).
Scene emissionGrid(const std::vector<double>& values) {
    Scene s = emptyScene(128, 128);
    const int side = int(std::ceil(std::sqrt(double(values.size()))));
    const int plane = addMesh(s, PrimitiveKind::Plane);
    for (std::size_t k = 0; k < values.size(); ++k) {
        Material m{.name = "e" + std::to_string(k)};
        m.emission = glm::dvec3(values[k], values[k] * 0.5, values[k] * 0.25);
        const int material = addMaterial(s, m);
        const glm::dvec3 at(double(k % std::size_t(side)), 0.0, double(k / std::size_t(side)));
        addInstance(s, plane, glm::translate(glm::dmat4(1.0), at), material);
    }
    const double centre = 0.5 * (side - 1);
    lookAt(s, {centre, 10.0, centre}, {centre, 0.0, centre}, {0.0, 0.0, -1.0});
    s.camera.projection = Projection::Orthographic;
    s.camera.ortho_half_height = 0.5 * side;
    s.image.background = {0.3, 0.0, 2.0};
    return s;
}

TEST(TonemapPass, EncodesExtremeAndBoundaryRadianceLikeThePngWriter) {
    std::vector<double> values = {0.0, 1e-30, 0.0031308, 0.0031309, 0.5, 1.0, 7.24, 7.25, 8.0, 1e4, 1e19, 1e30, 3e38};
    for (int k = 0; values.size() < 64; ++k) values.push_back(std::pow(10.0, -5.0 + 0.2 * k));
    Scene scene = emissionGrid(values);
    for (Tonemap tonemap : {Tonemap::Clamp, Tonemap::Reinhard, Tonemap::Aces}) {
        scene.image.tonemap = tonemap;
        scene.image.exposure = 1.0;
        const FrameResult linear = renderOrFail(scene);
        const FrameResult shown = displayFrame(scene, DisplayView::Final);
        const DisplayDifference d = compareWithCpuEncoding(scene, linear, shown);
        EXPECT_EQ(d.pixels_over, 0u) << "tonemap " << int(tonemap) << ": " << d.first;
    }
}

DumpPixel dumpPixel(const DumpBuffers& d, std::size_t i) {
    auto rgb = [i](const std::vector<float>& v) { return glm::dvec3(v[4 * i], v[4 * i + 1], v[4 * i + 2]); };
    DumpPixel p;
    p.albedo = rgb(d.albedo);
    p.normal = rgb(d.world_normal);
    p.material = d.world_normal[4 * i + 3];
    p.position = rgb(d.world_position);
    p.z = d.world_position[4 * i + 3];
    p.ambient = rgb(d.ambient);
    p.diffuse = rgb(d.diffuse);
    p.specular = rgb(d.specular);
    p.lights = d.light_count[4 * i];
    p.shadowed = d.light_count[4 * i + 1];
    return p;
}

// Every view but the final image, against the dump of the same frame.
void expectViewsMatchTheDump(const Scene& scene, LightingStrategy strategy) {
    SCOPED_TRACE(strategyName(strategy));
    RenderOptions dump_options;
    dump_options.strategy = strategy;
    dump_options.dump = true;
    const FrameResult dumped = renderOrFail(scene, dump_options);
    ASSERT_TRUE(dumped.dump.has_value());
    const ViewScales scales = viewScalesOf(scene, scene.camera, scene.lights.size());
    const int w = scene.image.width, h = scene.image.height;
    for (int v = 1; v < kDisplayViewCount; ++v) {
        const DisplayView view = DisplayView(v);
        RenderOptions options;
        options.strategy = strategy;
        const FrameResult shown = displayFrame(scene, view, options);
        DisplayDifference d;
        std::size_t differing = 0, label_pixels = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t i = std::size_t(y) * w + x;
                const Rgb8 got = displayPixel(shown.display, i);
                const bool heatmap = view == DisplayView::LightCount || view == DisplayView::Shadowed;
                const LegendPart legend = heatmap ? legendPartOf(x, y, w, h) : LegendPart::None;
                if (legend == LegendPart::Labels) {  // black, or white where a digit is
                    const bool black = got == Rgb8{0, 0, 0}, white = got == Rgb8{255, 255, 255};
                    EXPECT_TRUE(black || white) << "legend pixel " << x << "," << y;
                    label_pixels += white;
                    continue;
                }
                const Rgb8 want = legend == LegendPart::Bar ? legendBarColor(x, w)
                                                            : expectedDisplay(view, dumpPixel(*dumped.dump, i), scales);
                differing += got != want;
                addPixel(d, x, y, got, want, 1);
            }
        EXPECT_EQ(d.pixels_over, 0u) << displayViewName(view) << ": " << d.first;
        std::printf("%s, view %s: %zu of %d pixels one code value off\n", strategyName(strategy),
                    displayViewName(view), differing, w * h);
        if ((view == DisplayView::LightCount || view == DisplayView::Shadowed) && w >= kLegendMinWidth &&
            h >= kLegendMinHeight) {
            EXPECT_GT(label_pixels, 20u) << "the legend's labels are drawn";
        }
    }
}

TEST(DebugViewPass, EveryViewIsTheDumpsChannelAfterTheDocumentedMapping) {
    const Scene scene = showcase();
    const ViewScales scales = viewScalesOf(scene, scene.camera, scene.lights.size());
    const DisplayMapping mapping = displayMappingFor(sceneBox(scene), scene.camera, scene.lights.size());
    // The viewer's scales are the documented ones (1e-12: double rounding of the same sums).
    EXPECT_NEAR(mapping.depth_near, scales.depth_near, 1e-12);
    EXPECT_NEAR(mapping.depth_far, scales.depth_far, 1e-12);
    EXPECT_EQ(mapping.box_min, scales.box_min);
    EXPECT_EQ(mapping.box_max, scales.box_max);
    expectViewsMatchTheDump(scene, LightingStrategy::DeferredNaive);
}

TEST(DebugViewPass, TheHeatmapSpansManyLightsAndMarksMoreThanTheScaleInWhite) {
    Scene scene = showcase();
    // 40 more point lights with ranges: 44 lights per pixel under deferred-naive, which
    // evaluates every light everywhere; fewer where a strategy culls them.
    for (int i = 0; i < 40; ++i) {
        Light l;
        l.type = LightType::Point;
        l.position = {-4.0 + 0.2 * i, 1.0, 2.0};
        l.intensity = glm::dvec3(0.05);
        l.range = 1.5;
        scene.lights.push_back(l);
    }
    // Every strategy with a G-buffer, so that those which cull lights per tile or cluster
    // show their varying counts too.
    for (LightingStrategy strategy : knownStrategies())
        if (strategy != LightingStrategy::Auto && strategyUsesGBuffer(strategy)) expectViewsMatchTheDump(scene, strategy);
    // A scale below the frame's count: every lit pixel evaluated more lights than it, white.
    RenderOptions options;
    options.strategy = LightingStrategy::DeferredNaive;  // every pixel evaluates all 44
    options.display = displayOf(scene, DisplayView::LightCount);
    options.display->mapping.light_scale = 8.0;
    options.dump = true;
    auto shown = sharedRenderer().renderFrame(frameInputOf(scene), options);
    ASSERT_TRUE(shown) << shown.error().message;
    const std::size_t centre = std::size_t(kHeight / 2) * kWidth + kWidth / 2;  // the floor
    EXPECT_EQ(displayPixel(shown->display, centre), (Rgb8{255, 255, 255}));
}

TEST(DebugViewPass, TheShadowedViewIsTheDumpsShadowedCount) {
    // The showcase with every light casting: the views against the same frame's dump, where
    // `shadowed` counts the occluding lights (the ramp ends at the lights that cast).
    Scene scene = showcase();
    std::size_t casting = 0;
    for (Light& l : scene.lights)
        if (lightKind(l.type).shadows) {
            l.shadow.casts = true;
            l.shadow.map_size = 256;
            ++casting;
        }
    ASSERT_GE(casting, 2u);
    for (LightingStrategy strategy : {LightingStrategy::DeferredNaive, LightingStrategy::Volumes, LightingStrategy::Tiled})
        expectViewsMatchTheDump(scene, strategy);
    // Not vacuous: some pixels are occluded from one light, some from more than one.
    RenderOptions options;
    options.dump = true;
    const FrameResult dumped = renderOrFail(scene, options);
    ASSERT_TRUE(dumped.dump.has_value());
    std::size_t one = 0, more = 0;
    for (std::size_t i = 1; i < dumped.dump->light_count.size(); i += 4) {
        one += dumped.dump->light_count[i] == 1.0f;
        more += dumped.dump->light_count[i] > 1.0f;
    }
    EXPECT_GT(one, 100u);
    EXPECT_GT(more, 0u);
}

TEST(DisplayTargets, ResizedFramesMatchFreshOnesAtTheNewSize) {
    // The same renderer from size to size: the pool must release and reallocate the display
    // target and the decoded layers, never show a stale or mis-sized one.
    const Scene first = showcase();
    ASSERT_TRUE(sharedRenderer().setScene(first));
    for (auto [w, h] : {std::pair{96, 54}, std::pair{160, 90}, std::pair{64, 36}, std::pair{200, 100}}) {
        Scene scene = showcase(w, h);
        auto linear = sharedRenderer().renderFrame(frameInputOf(scene), RenderOptions{});
        ASSERT_TRUE(linear) << linear.error().message;
        const FrameResult shown = displayFrame(scene, DisplayView::Final);
        const DisplayDifference d = compareWithCpuEncoding(scene, *linear, shown);
        EXPECT_EQ(d.pixels_over, 0u) << w << "x" << h << ": " << d.first;
        const FrameResult normals = displayFrame(scene, DisplayView::Normals);
        EXPECT_EQ(normals.display.width, w);
        EXPECT_EQ(sharedRenderer().targets().width(), w);
        EXPECT_EQ(sharedRenderer().targets().height(), h);
    }
}

// Where the lighting pass writes the display image itself, the bytes are the tonemap pass's:
// disable_skips keeps the radiance target and the tonemap pass, on the same frame.
TEST(DisplayTargets, TheLightingPassEncodesTheDisplayImageAsTheTonemapPassDoes) {
    Scene scene = showcase();
    scene.image.tonemap = Tonemap::Aces;
    scene.image.exposure = 1.7;
    scene.image.background = {0.2, 0.9, 40.0};  // a background the operator and sRGB both bend
    ASSERT_TRUE(sharedRenderer().setScene(scene));
    for (LightingStrategy strategy :
         {LightingStrategy::DeferredNaive, LightingStrategy::Tiled, LightingStrategy::Clustered}) {
        RenderOptions fused;
        fused.strategy = strategy;
        RenderOptions separate = fused;
        separate.disable_skips = true;
        const FrameResult a = displayFrame(scene, DisplayView::Final, fused);
        const FrameResult b = displayFrame(scene, DisplayView::Final, separate);
        ASSERT_EQ(a.display.pixels.size(), b.display.pixels.size());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < a.display.pixels.size(); ++i) differing += a.display.pixels[i] != b.display.pixels[i];
        EXPECT_EQ(differing, 0u) << strategyName(strategy);
        EXPECT_TRUE(a.plan.features.encode_display) << strategyName(strategy);
        EXPECT_FALSE(b.plan.features.encode_display) << strategyName(strategy);
    }
    // Tiled lighting in its compute shader (--culling gpu) writes the radiance: the tonemap
    // pass encodes it.
    RenderOptions gpu;
    gpu.strategy = LightingStrategy::Tiled;
    gpu.culling = LightCulling::Gpu;
    const FrameResult c = displayFrame(scene, DisplayView::Final, gpu);
    EXPECT_FALSE(c.plan.features.encode_display);
    EXPECT_TRUE(c.plan.runs("tonemap"));
    ASSERT_EQ(c.display.width, scene.image.width);
}

const PlannedPass& passOf(const FramePlan& plan, const std::string& name) {
    for (const PlannedPass& p : plan.passes)
        if (p.name == name) return p;
    throw std::logic_error("no pass " + name);
}

bool isLive(const FramePlan& plan, const std::string& resource) {
    return std::find(plan.live_resources.begin(), plan.live_resources.end(), resource) != plan.live_resources.end();
}

TEST(DisplayGraph, ReadsOnlyWhatTheViewShowsAndNeverReadsBack) {
    const Scene scene = showcase();
    auto planFor = [&](DisplayView view, LightingStrategy strategy = LightingStrategy::Auto) {
        RenderOptions o;
        o.strategy = strategy;
        o.display = displayOf(scene, view);
        o.dump = displayViewNeedsGBuffer(view);
        auto plan = Renderer::plan(scene, o);
        EXPECT_TRUE(plan) << plan.error().message;
        return *plan;
    };
    const FramePlan final_view = planFor(DisplayView::Final);
    for (const PlannedPass& p : final_view.passes) EXPECT_NE(p.name, "readback") << "the frame stays on the GPU";
    // Nothing after lighting reads the radiance: the lighting pass writes the display image
    // (passes/lighting_pass.h), and no radiance target is allocated.
    EXPECT_FALSE(final_view.runs("tonemap")) << passOf(final_view, "tonemap").reason;
    EXPECT_TRUE(final_view.features.encode_display);
    EXPECT_FALSE(isLive(final_view, "hdr.radiance"));
    for (const TargetInfo& t : final_view.targets) EXPECT_NE(t.name, "hdr.radiance");
    const FramePlan volumes = planFor(DisplayView::Final, LightingStrategy::Volumes);
    EXPECT_TRUE(volumes.runs("tonemap")) << "the light volumes blend into the radiance";
    EXPECT_FALSE(volumes.features.encode_display);
    EXPECT_FALSE(final_view.runs("debug-view"));
    EXPECT_TRUE(final_view.runs("present"));
    EXPECT_FALSE(final_view.runs("decode"));

    const FramePlan normals = planFor(DisplayView::Normals);
    EXPECT_TRUE(normals.runs("decode"));
    EXPECT_TRUE(normals.runs("debug-view"));
    EXPECT_FALSE(normals.runs("tonemap"));
    EXPECT_FALSE(isLive(normals, "hdr.terms")) << "no term is shown";
    EXPECT_FALSE(isLive(normals, "gbuffer.ids")) << "nothing reads the ids";

    const FramePlan diffuse = planFor(DisplayView::Diffuse);
    EXPECT_FALSE(diffuse.runs("decode")) << passOf(diffuse, "decode").reason;
    EXPECT_TRUE(isLive(diffuse, "hdr.terms"));

    const FramePlan forward = planFor(DisplayView::Albedo, LightingStrategy::Forward);
    EXPECT_TRUE(forward.runs("tonemap")) << "no G-buffer: the final image instead";
    EXPECT_NE(passOf(forward, "tonemap").reason.find("needs a G-buffer"), std::string::npos);
    EXPECT_FALSE(forward.runs("debug-view"));
    EXPECT_TRUE(forward.runs("present"));
}

TEST(DisplayGraph, AForwardFramesDebugViewShowsTheFinalImage) {
    const Scene scene = showcase();
    RenderOptions forward;
    forward.strategy = LightingStrategy::Forward;
    const FrameResult linear = renderOrFail(scene, forward);
    const FrameResult shown = displayFrame(scene, DisplayView::Albedo, forward);
    EXPECT_EQ(compareWithCpuEncoding(scene, linear, shown).pixels_over, 0u);
}

}  // namespace
}  // namespace gbr::test
