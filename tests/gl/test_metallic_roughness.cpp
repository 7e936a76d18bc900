// glTF metallicRoughness textures sampled per pixel (SPEC 3): the geometry pass
// samples metallic (B) and roughness (G), the G-buffer carries them in both layouts, and the
// lighting derives the Phong terms per pixel with docs/gltf.md's rule, as the CPU reference
// does per hit. Checked against the reference, against the per-material approximation it
// replaces, and for the shader path being compiled only where a material needs it.
#include "support/gl_test_support.h"

#include "image/metrics.h"
#include "reference/reference_renderer.h"
#include "scene/metallic_roughness.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>

namespace gbr::test {
namespace {

constexpr int kGlLinear = 0x2601;
constexpr int kGlClampToEdge = 0x812F;

// A 16x16 metallicRoughness texture: smooth metal on the left, rough plastic on the right,
// blended over the middle columns, with a vertical ripple in the roughness; or `uniform`
// (metallic 0.6, roughness 0.3 everywhere), where filtering cannot change a texel.
Texture metallicRoughnessTexture(bool uniform) {
    Texture t;
    t.name = "metallic-roughness";
    t.width = t.height = 16;
    t.srgb = false;
    // The reference's definition of sampling (bilinear at the base level, SPEC 8).
    t.sampler = {kGlLinear, kGlLinear, kGlClampToEdge, kGlClampToEdge};
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            const double metal = uniform ? 0.6 : std::clamp((10.0 - x) / 4.0, 0.0, 1.0);
            const double rough = uniform ? 0.3 : 0.15 + 0.75 * (1.0 - metal) + 0.05 * std::sin(y * 0.8);
            t.rgba8.insert(t.rgba8.end(), {0, std::uint8_t(std::lround(255 * rough)),
                                           std::uint8_t(std::lround(255 * metal)), 255});
        }
    return t;
}

// A floor of the glTF material under a point light and a sun, seen from above at an angle
// so that the point light's highlight crosses from the metal half to the plastic half.
Scene metallicRoughnessScene(bool with_texture, bool uniform = false) {
    Scene s = emptyScene(160, 90);
    s.textures.push_back(metallicRoughnessTexture(uniform));
    Material m;
    m.name = "gold and plastic";
    m.color = {0.9, 0.65, 0.3};
    m.metallic = 1.0;
    m.roughness = 1.0;
    if (with_texture) {
        m.metallic_roughness_texture.texture = 0;
    }
    // The material's own terms: the rule at the texture's mean, as the glTF loader sets them.
    double mean_metal = 0.0, mean_rough = 0.0;
    for (std::size_t i = 0; i < s.textures[0].rgba8.size(); i += 4) {
        mean_rough += s.textures[0].rgba8[i + 1] / 255.0;
        mean_metal += s.textures[0].rgba8[i + 2] / 255.0;
    }
    const double n = double(s.textures[0].rgba8.size() / 4);
    const PhongTerms terms = phongFromMetallicRoughness(m.color, mean_metal / n, mean_rough / n);
    m.specular_color = terms.specular_color;
    m.k_ambient = terms.k_ambient;
    m.k_diffuse = terms.k_diffuse;
    m.k_specular = terms.k_specular;
    m.shininess = terms.shininess;
    const int material = addMaterial(s, m);
    addInstance(s, addMesh(s, PrimitiveKind::Plane), glm::scale(glm::dmat4(1.0), glm::dvec3(4, 1, 2.25)), material);
    lookAt(s, {0.0, 2.2, 2.0}, {0.0, 0.0, 0.0});
    s.camera.fov_y_deg = 55.0;
    Light point;
    point.type = LightType::Point;
    point.position = {0.0, 1.2, -1.0};
    point.intensity = {2.0, 2.0, 2.0};
    point.attenuation = {1.0, 0.0, 0.5};
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(0.2, -1.0, 0.3));
    sun.intensity = {0.4, 0.4, 0.4};
    s.lights = {point, sun};
    s.ambient = {0.2, 0.2, 0.2};
    return s;
}

ChannelImage radianceOf(const FrameResult& frame) {
    ChannelImage out;
    out.width = frame.radiance.width;
    out.height = frame.radiance.height;
    const std::size_t n = std::size_t(out.width) * out.height;
    for (const char* c : {"R", "G", "B", "A"}) out.channels.push_back({c, std::vector<float>(n)});
    for (std::size_t p = 0; p < n; ++p)
        for (int c = 0; c < 4; ++c) out.channels[std::size_t(c)].values[p] = frame.radiance.pixels[p * 4 + c];
    return out;
}

ImageMetrics compareOrFail(const ChannelImage& a, const ChannelImage& b) {
    auto m = compareImages(a, b);
    if (!m) {
        ADD_FAILURE() << m.error().message;
        return {};
    }
    return *m;
}

TEST(MetallicRoughness, PerPixelTermsAgreeWithTheReferenceInBothLayouts) {
    const Scene scene = metallicRoughnessScene(true);
    auto reference = renderReference(scene, {.cutoff = 0.0, .threads = 2, .progress = false, .terms = false, .ids = false});
    ASSERT_TRUE(reference) << reference.error().message;
    struct Run {
        const char* name;
        RenderOptions options;
        // Base-level bilinear sampling in fixed point (llvmpipe: 8-bit sub-texel weights, so
        // ~1/256 of a texel step), turned by the rule into shininess and k terms: the same
        // order as the base-level texture rows of docs/accuracy.md (5e-3; measured 2.4e-3). The compact layout
        // adds 8-bit metallic and sRGB albedo (RMS 2.7e-3 / s relative) and the 16-bit
        // roughness: 1e-2.
        double bound;
    };
    const Run runs[] = {
        {"deferred-naive/full", {.strategy = LightingStrategy::DeferredNaive, .cutoff = 0.0}, 5e-3},
        {"deferred-naive/compact",
         {.strategy = LightingStrategy::DeferredNaive, .gbuffer = GBufferLayoutKind::Compact, .cutoff = 0.0}, 1e-2},
        {"forward", {.strategy = LightingStrategy::Forward, .cutoff = 0.0}, 5e-3},
    };
    // A uniform texture leaves filtering nothing to round: what remains is the rule in float
    // against the rule in double, float rounding only (measured 7e-7 with full).
    const Scene uniform = metallicRoughnessScene(true, true);
    auto uniform_reference =
        renderReference(uniform, {.cutoff = 0.0, .threads = 2, .progress = false, .terms = false, .ids = false});
    ASSERT_TRUE(uniform_reference);
    const ImageMetrics exact =
        compareOrFail(radianceOf(renderOrFail(uniform, {.strategy = LightingStrategy::DeferredNaive, .cutoff = 0.0})),
                      *uniform_reference);
    std::printf("[metallic-roughness] %-7s uniform texture, full  rel_rmse %.2e\n", backendUnderTestName().c_str(),
                exact.relative_rmse);
    EXPECT_LE(exact.relative_rmse, 1e-5) << "the GLSL rule against scene/metallic_roughness.cpp";
    for (const Run& run : runs) {
        const FrameResult frame = renderOrFail(scene, run.options);
        EXPECT_TRUE(frame.plan.features.metallic_roughness_textures);
        const ImageMetrics m = compareOrFail(radianceOf(frame), *reference);
        std::printf("[metallic-roughness] %-7s %-22s rel_rmse %.2e  max/peak %.2e  psnr %.1f dB\n",
                    backendUnderTestName().c_str(), run.name, m.relative_rmse, m.max_abs / m.peak_radiance_b,
                    m.psnr_db);
        EXPECT_LE(m.relative_rmse, run.bound) << run.name;
        EXPECT_EQ(m.nonfinite_a.nan_pixels + m.nonfinite_a.inf_pixels, 0u);
    }
}

// The per-material approximation (the texture's mean for every pixel) is what the renderers
// did before; the per-pixel image must differ from it clearly, and the reference's
// per-material image must match GL's per-material one (both sides changed, not one).
TEST(MetallicRoughness, PerPixelDiffersFromTheTexturesMean) {
    const Scene per_pixel = metallicRoughnessScene(true);
    const Scene mean = metallicRoughnessScene(false);
    const FrameResult a = renderOrFail(per_pixel, {.cutoff = 0.0});
    const FrameResult b = renderOrFail(mean, {.cutoff = 0.0});
    EXPECT_FALSE(b.plan.features.metallic_roughness_textures) << "compiled out without such a texture";
    const ImageMetrics differ = compareOrFail(radianceOf(a), radianceOf(b));
    std::printf("[metallic-roughness] per pixel vs mean: rel_rmse %.3f\n", differ.relative_rmse);
    EXPECT_GT(differ.relative_rmse, 0.1) << "the smooth metal half and the rough half must look different";
    auto reference_mean = renderReference(mean, {.cutoff = 0.0, .threads = 2, .progress = false, .terms = false, .ids = false});
    ASSERT_TRUE(reference_mean);
    EXPECT_LE(compareOrFail(radianceOf(b), *reference_mean).relative_rmse, 1e-5) << "untextured: float rounding only";
}

TEST(MetallicRoughness, ThePathIsCompiledOnlyWhereAMaterialNeedsIt) {
    auto with = Renderer::plan(metallicRoughnessScene(true), {});
    auto without = Renderer::plan(metallicRoughnessScene(false), {});
    ASSERT_TRUE(with && without);
    auto decision = [](const FramePlan& plan) {
        for (const ShaderPathDecision& d : plan.shader_paths)
            if (d.name == "metallic-roughness-textures") return d;
        ADD_FAILURE() << "no decision for metallic-roughness-textures";
        return ShaderPathDecision{};
    };
    EXPECT_TRUE(decision(*with).compiled);
    EXPECT_NE(decision(*with).reason.find("gold and plastic"), std::string::npos) << decision(*with).reason;
    EXPECT_FALSE(decision(*without).compiled);
    EXPECT_EQ(decision(*without).reason, "no material samples a metallicRoughness texture");
}

}  // namespace
}  // namespace gbr::test
