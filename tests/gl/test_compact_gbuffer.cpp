// The compact G-buffer (SPEC 5): at most 16 bytes per pixel in the plan, what it
// decodes to against what `full` stores (each encoding's own error), and the targets
// on the showcase and the benchmark scene against the CPU reference: PSNR of the tonemapped
// image >= 50 dB and no tonemapped pixel off by more than 2/255. Each test prints
// "[compact] ..." lines: the numbers of docs/accuracy.md, "Compact G-buffer".
#include "support/gl_test_support.h"

#include "render/frame_image.h"

#include "image/metrics.h"
#include "image/tonemap.h"
#include "reference/reference_renderer.h"
#include "scene/scene_loader.h"

#include <cstdio>
#include <filesystem>

namespace gbr::test {
namespace {

namespace fs = std::filesystem;

Scene manyLightsScene(int width, int height) {
    auto scene = loadScene(fs::path(GBR_SOURCE_DIR) / "scenes" / "many-lights.json", {});
    if (!scene) {
        ADD_FAILURE() << scene.error().message;
        return {};
    }
    scene->image.width = width;
    scene->image.height = height;
    return std::move(*scene);
}

Scene showcase(int width, int height) {
    Scene s = builtinShowcaseScene();
    s.image.width = width;
    s.image.height = height;
    return s;
}

TEST(CompactGBuffer, SixteenBytesPerPixelInThePlan) {
    const Scene s = showcase(160, 90);
    auto plan = Renderer::plan(s, {.gbuffer = GBufferLayoutKind::Compact});
    ASSERT_TRUE(plan) << plan.error().message;
    EXPECT_EQ(plan->gbuffer_bytes_per_pixel, 16);
    EXPECT_NE(plan->explain().find("g-buffer (16 bytes/pixel)"), std::string::npos) << plan->explain();
    EXPECT_NE(plan->explain().find("g-buffer compact"), std::string::npos);
    auto full = Renderer::plan(s, {.gbuffer = GBufferLayoutKind::Full});
    ASSERT_TRUE(full);
    EXPECT_EQ(full->gbuffer_bytes_per_pixel, 52);
    const Scene many = manyLightsScene(160, 90);
    auto many_plan = Renderer::plan(many, {.gbuffer = GBufferLayoutKind::Compact});
    ASSERT_TRUE(many_plan);
    EXPECT_EQ(many_plan->gbuffer_bytes_per_pixel, 16);
}

TEST(CompactGBuffer, RefusesMoreMaterialsThanItsSixteenBitIndexHolds) {
    Scene s = showcase(32, 18);
    while (s.materials.size() <= (1u << 16)) s.materials.push_back(s.materials.back());
    auto plan = Renderer::plan(s, {.gbuffer = GBufferLayoutKind::Compact});
    ASSERT_FALSE(plan);
    EXPECT_EQ(plan.error().code, ExitCode::BadInput);
    EXPECT_NE(plan.error().message.find("--gbuffer full"), std::string::npos) << plan.error().message;
    EXPECT_TRUE(Renderer::plan(s, {.gbuffer = GBufferLayoutKind::Full}));
}

// The showcase with a metallicRoughness texture on every material: the compact layout's
// variant that stores C_dif in 8 bits to make room for metallic and roughness.
Scene showcaseWithMetallicRoughness(int width, int height) {
    Scene s = showcase(width, height);
    Texture t;
    t.name = "metallic-roughness";
    t.width = t.height = 2;
    t.srgb = false;
    t.rgba8 = {0, 60, 255, 255, 0, 200, 0, 255, 0, 120, 128, 255, 0, 255, 30, 255};
    s.textures.push_back(t);
    for (Material& m : s.materials) m.metallic_roughness_texture.texture = int(s.textures.size()) - 1;
    return s;
}

// Each encoding against the full layout's floats, through the dump's decoded channels (the
// same decode the lighting runs): the normal within the octahedral 16-bit grid, C_dif within
// half a 16-bit sRGB step (8-bit with metallicRoughness textures), the position within the
// float depth's precision, the material exactly.
void checkDecode(const Scene& s, double albedo_step) {
    const FrameResult full = renderOrFail(s, {.gbuffer = GBufferLayoutKind::Full, .cutoff = 0.0, .dump = true});
    const FrameResult compact = renderOrFail(s, {.gbuffer = GBufferLayoutKind::Compact, .cutoff = 0.0, .dump = true});
    ASSERT_TRUE(full.dump && compact.dump);
    const DumpBuffers& f = *full.dump;
    const DumpBuffers& c = *compact.dump;
    double worst_angle = 0.0, worst_srgb = 0.0, worst_position = 0.0;
    std::size_t surfaces = 0;
    for (std::size_t p = 0; p < f.world_normal.size() / 4; ++p) {
        if (!(f.world_normal[p * 4 + 3] >= 0.0f)) continue;  // background
        ++surfaces;
        ASSERT_EQ(c.world_normal[p * 4 + 3], f.world_normal[p * 4 + 3]) << "material at pixel " << p;
        const glm::dvec3 nf(f.world_normal[p * 4], f.world_normal[p * 4 + 1], f.world_normal[p * 4 + 2]);
        const glm::dvec3 nc(c.world_normal[p * 4], c.world_normal[p * 4 + 1], c.world_normal[p * 4 + 2]);
        worst_angle = std::max(worst_angle, glm::length(glm::cross(nf, nc)));
        for (int k = 0; k < 3; ++k)
            worst_srgb = std::max(worst_srgb, std::abs(srgbEncode(c.albedo[p * 4 + k]) - srgbEncode(f.albedo[p * 4 + k])));
        const glm::dvec3 pf(f.world_position[p * 4], f.world_position[p * 4 + 1], f.world_position[p * 4 + 2]);
        const glm::dvec3 pc(c.world_position[p * 4], c.world_position[p * 4 + 1], c.world_position[p * 4 + 2]);
        worst_position = std::max(worst_position, glm::length(pc - pf) / f.world_position[p * 4 + 3]);
    }
    std::printf("[compact] decode vs full: %zu pixels, normal %.2e rad, albedo %.2e sRGB (step %.2e), position %.2e of the distance\n",
                surfaces, worst_angle, worst_srgb, albedo_step, worst_position);
    ASSERT_GT(surfaces, 1000u);
    // The octahedral grid's step is 1/32767 per coordinate; the precise encoding's worst
    // angle is 4.3e-5 rad (a float emulation over 2 million random normals; rounding each
    // coordinate gives 6.4e-5), and the two layouts' world transforms add ~1e-7.
    EXPECT_LT(worst_angle, 5e-5);
    // Half a step, plus the float rounding of the sRGB transfer functions (~2e-7).
    EXPECT_LT(worst_srgb, 0.5 * albedo_step + 1e-6);
    // Depth holds 1/d to float precision; reconstruction and the two world transforms add a
    // few float roundings of the view-space coordinates: 1e-6 of the distance is ~8 ulps.
    EXPECT_LT(worst_position, 1e-6);
}

TEST(CompactGBuffer, DecodesToWhatFullStoresWithinEachEncodingsStep) {
    checkDecode(showcase(160, 90), 1.0 / 65535.0);
    checkDecode(showcaseWithMetallicRoughness(160, 90), 1.0 / 255.0);
}

struct Targets {
    ImageMetrics metrics;
    int worst_step = 0;          // largest difference of a tonemapped 8-bit value
    std::size_t over_two = 0;    // values off by more than 2/255
};

// The tonemapped comparison over the pixels where both see the same triangle (edges where
// the rasteriser and the ray pick different triangles are coverage, not shading: SPEC 8).
Targets measure(const Scene& scene, const ChannelImage& reference, GBufferLayoutKind layout) {
    const FrameResult frame = renderOrFail(scene, {.strategy = LightingStrategy::DeferredNaive, .gbuffer = layout,
                                                   .cutoff = 0.0, .write_ids = true});
    EXPECT_FALSE(frame.object_ids.empty()) << "the comparison needs the frame's triangle ids";
    const ChannelImage gl = frameChannels(frame);
    const ToneMapping mapping{scene.image.tonemap, scene.image.exposure};
    Targets t;
    auto metrics = compareImages(gl, reference, {.tonemap = mapping});
    if (!metrics) {
        ADD_FAILURE() << metrics.error().message;
        return t;
    }
    t.metrics = *metrics;
    const ImageChannel* ro = reference.find("object.X");
    const ImageChannel* rp = reference.find("primitive.X");
    for (std::size_t p = 0; p < frame.object_ids.size(); ++p) {
        if (frame.object_ids[p] < 0 || frame.object_ids[p] != ro->values[p] || frame.primitive_ids[p] != rp->values[p])
            continue;
        for (int c = 0; c < 3; ++c) {
            const int a = encodeDisplay8(gl.channels[std::size_t(c)].values[p], mapping);
            const int b = encodeDisplay8(reference.channels[std::size_t(c)].values[p], mapping);
            t.worst_step = std::max(t.worst_step, std::abs(a - b));
            t.over_two += std::abs(a - b) > 2;
        }
    }
    return t;
}

void checkTargets(const char* name, const Scene& scene) {
    auto reference = renderReference(scene, {.cutoff = 0.0, .threads = 2, .progress = false, .terms = false});
    ASSERT_TRUE(reference) << reference.error().message;
    for (GBufferLayoutKind layout : gbufferLayoutKinds()) {
        const Targets t = measure(scene, *reference, layout);
        const ImageMetrics& m = t.metrics;
        std::printf("[compact] %-12s %-7s %-7s %dx%d psnr %.1f dB  rel_rmse %.2e  worst step %d/255  over 1/255 %zu  "
                    "over 2/255 %zu  compared %zu\n",
                    name, backendUnderTestName().c_str(), gbufferLayoutName(layout), scene.image.width,
                    scene.image.height, m.psnr_db, m.relative_rmse, t.worst_step, m.pixels_over_one_step, t.over_two,
                    m.compared_pixels);
        std::fflush(stdout);
        SCOPED_TRACE(std::string(name) + " " + gbufferLayoutName(layout));
        ASSERT_GT(m.compared_pixels, 1000u);
        // The targets for the compact layout; full meets them with room to spare.
        EXPECT_GE(m.psnr_db, 50.0);
        EXPECT_LE(t.worst_step, 2);
    }
}

TEST(CompactGBuffer, ShowcaseMeetsTheTargets) { checkTargets("showcase", showcase(480, 270)); }

TEST(CompactGBuffer, BenchmarkSceneMeetsTheTargets) { checkTargets("many-lights", manyLightsScene(320, 180)); }

// The compact layout against full, both GL, so only the encodings differ: tonemapped metrics
// and the largest difference of a tonemapped 8-bit value.
struct AgainstFull {
    ImageMetrics metrics;
    int worst_step = 0;
};

AgainstFull compactAgainstFull(const Scene& s) {
    const FrameResult full = renderOrFail(s, {.gbuffer = GBufferLayoutKind::Full, .cutoff = 0.0});
    const FrameResult compact = renderOrFail(s, {.gbuffer = GBufferLayoutKind::Compact, .cutoff = 0.0});
    const ToneMapping mapping{s.image.tonemap, s.image.exposure};
    AgainstFull out;
    auto m = compareImages(compact.radiance, full.radiance, {.tonemap = mapping});
    EXPECT_TRUE(m) << (m ? "" : m.error().message);
    if (!m) return out;
    out.metrics = *m;
    for (std::size_t i = 0; i < full.radiance.pixels.size(); ++i)
        if (i % 4 != 3)
            out.worst_step = std::max(out.worst_step, std::abs(int(encodeDisplay8(compact.radiance.pixels[i], mapping)) -
                                                               int(encodeDisplay8(full.radiance.pixels[i], mapping))));
    return out;
}

// The variant with 8-bit C_dif (a metallicRoughness texture in the scene) keeps the targets
// against the full layout. Against the reference both layouts alike are dominated by GL's
// fixed-point filtering of the metallicRoughness texture (8-bit weights: ~1/256 of a texel
// step in roughness, which the rule turns into a few percent of shininess; measured 48 dB
// full, 47 dB compact), which is not the layout's error.
TEST(CompactGBuffer, ShowcaseWithMetallicRoughnessKeepsTheTargetsAgainstFull) {
    const AgainstFull d = compactAgainstFull(showcaseWithMetallicRoughness(480, 270));
    std::printf("[compact] showcase+mr  %-7s compact vs full: psnr %.1f dB  rel_rmse %.2e  worst step %d/255\n",
                backendUnderTestName().c_str(), d.metrics.psnr_db, d.metrics.relative_rmse, d.worst_step);
    EXPECT_GE(d.metrics.psnr_db, 50.0);
    EXPECT_LE(d.worst_step, 2);
}

// The targets against full on the scenes docs/accuracy.md tabulates beyond the two above: the
// target scenes, a scene of arbitrary colours and a textured glTF model (16-bit and 8-bit
// C_dif). Bounds: the targets, PSNR >= 50 dB and no tonemapped value off by more than 2/255,
// as the reference comparison has them; measured 57 to 82 dB and a worst step of 1/255, so
// the bounds hold with room and fail only on an encoding that lost precision.
TEST(CompactGBuffer, EncodingsAgainstFullKeepTheTargets) {
    std::vector<std::pair<std::string, Scene>> scenes;
    scenes.emplace_back("showcase", showcase(480, 270));
    scenes.emplace_back("many-lights", manyLightsScene(320, 180));
    auto materials = loadScene(fs::path(GBR_SOURCE_DIR) / "scenes" / "accuracy" / "materials.json", {});
    ASSERT_TRUE(materials) << materials.error().message;
    scenes.emplace_back("materials", *materials);
    const fs::path helmet = fs::path(GBR_GLTF_SAMPLES) / "DamagedHelmet" / "DamagedHelmet.glb";
    if (fs::exists(helmet)) {
        auto s = loadScene(helmet, {});
        ASSERT_TRUE(s) << s.error().message;
        s->image.width = 320;
        s->image.height = 180;
        scenes.emplace_back("DamagedHelmet", *s);
    }
    for (auto& [name, scene] : scenes) {
        SCOPED_TRACE(name);
        const AgainstFull d = compactAgainstFull(scene);
        std::printf("[compact] encodings %-14s vs full: psnr %.1f dB  rel_rmse %.2e  worst step %d/255\n", name.c_str(),
                    d.metrics.psnr_db, d.metrics.relative_rmse, d.worst_step);
        EXPECT_GE(d.metrics.psnr_db, 50.0);
        EXPECT_LE(d.worst_step, 2);
    }
}

}  // namespace
}  // namespace gbr::test
