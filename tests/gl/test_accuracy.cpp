// The accuracy suite: the GL renderer, with both `forward` and `deferred-naive`,
// measured against the CPU double-precision reference (SPEC 8) with `--cutoff 0` on both
// sides, so the only differences left are float arithmetic, rasterisation versus ray coverage
// at edges, and (for textured scenes) mipmapping, which the reference does not model by design.
//
// Every scene prints one line per strategy, "[accuracy] ...", whose numbers are the tables of
// docs/accuracy.md. The bounds, and why each is what it is, are next to their definitions
// below; docs/accuracy.md repeats them with the measured values.
//
// Coverage: the G-buffer's object/primitive ids (deferred-naive, write_ids) are compared with
// the reference's. Both strategies rasterise the same triangles with the same depth test
// (tests/gl/test_strategies_agree.cpp), so the deferred ids stand for forward too.
#include "support/gl_test_support.h"

#include "image/metrics.h"
#include "reference/reference_renderer.h"
#include "scene/scene_loader.h"
#include "scene/shadow_mode.h"

#include <glm/gtc/matrix_transform.hpp>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <unistd.h>

namespace gbr::test {
namespace {

namespace fs = std::filesystem;

// ----------------------------------------------------------------------------------------
// Bounds. All three are checked over the pixels where GL and reference see the same triangle
// (compareImages excludes the others and counts them as coverage mismatch).
struct Bounds {
    double relative_rmse;      // rmse / rms(reference)
    double max_abs_over_peak;  // max |GL - ref| / max over compared pixels of max(R,G,B) of ref
    double coverage_share;     // share of surface pixels whose visible triangle differs
    // share of surface pixels whose visible object differs (a pixel where only the triangle
    // within one object differs counts in coverage_share only)
    double object_coverage_share = 0.005;
};

// Untextured opaque scenes. The GL path evaluates exactly the reference's equations, in
// float instead of double, on the same float vertex data; the unit roundoff of float is
// 2^-24 = 6e-8. A pixel goes through ~50 dependent operations (interpolation, normalize,
// per-light falloff, cone and pow), and pow(x, shininess) multiplies the relative error of
// its base by the shininess (256 at most here): a few 1e-7 relative on typical pixels and up
// to ~1e-5 on a highlight of shininess 256, which is why RMSE (an average) gets 1e-5 and the
// worst pixel 1e-4 of the peak. We measure relative RMSE
// 9e-8..3e-6 and worst pixels 6e-7..2e-5 of the peak, 4x to 100x below (docs/accuracy.md).
// Coverage: the rasteriser (vertices snapped to a sub-pixel grid, top-left fill rule) and
// Möller–Trumbore in double disagree only on pixels whose centre lies within a snapping step
// (1/256 pixel on llvmpipe) of an edge, and on shared edges either triangle is right. The bound is
// 0.5%; measured: at most 0.09% on the scene files, 0.35% on the Duck, whose
// 4212 triangles over ~1450 pixels put an edge near most pixel centres.
constexpr Bounds kUntexturedBounds{1e-5, 1e-4, 0.005};

// MetalRoughSpheresNoTextures has 1.04 million triangles and at 160x90 covers ~6900 pixels:
// over a hundred triangles per pixel, so many pixel centres lie within a rasteriser snapping
// step of some interior edge, and which of two adjacent triangles of the same sphere is
// "visible" there is decided by that snapping, not by shading. Measured: 1.4% of the pixels,
// of which 0.05% differ in the object (sphere silhouettes). Bound: 4% (3x) for the triangle,
// the usual 0.5% for the object. Shading: its rough-to-smooth rows map to shininess up to
// 1024 (docs/gltf.md), and pow(r.v, n) multiplies the float error of r.v (~1.5e-7 from the
// interpolated normal and position) by n, so the worst highlight pixel is allowed
// 1024 * 1.5e-7 ~ 1.6e-4, bounded at 2.5e-4 of the peak (measured 1.7e-4 with the framing
// and the single light of an earlier loader, 1.0e-5 with today's, whose highlights fall on
// rougher spheres); relative RMSE, an average, keeps the 1e-5 bound.
constexpr Bounds kSubPixelTriangleBounds{1e-5, 2.5e-4, 0.04, 0.005};

// Toon materials (materials.json): ceil(f N) / N and s >= 0.5 are discontinuous, so a pixel
// whose f N lies within float rounding (~1e-7) of an integer may fall in the neighbouring band
// in float. fN changes by ~0.05 from one pixel to the next across a band edge here, so the
// chance per edge pixel is ~1e-7 / 0.05 = 2e-6, and none of the ~300 edge pixels of
// materials.json is affected: the untextured bounds hold unchanged. Should a scene change
// ever produce one, the max error jumps to a whole band (k_d I C / N) and this test says so.

// Base-level bilinear textures: every texture's sampler switched to GL_LINEAR for both
// filters (no mipmaps), which is the reference's definition (SPEC 8). GL then computes the
// same bilinear blend of sRGB-decoded texels, but in fixed point: llvmpipe filters with 8-bit
// sub-texel weights (1/256 of the texel contrast) and a reduced-precision sRGB decode, GPUs
// similarly (GL asks for no more), while the reference decodes and blends in double. That is
// an error of the order of one 8-bit step (1/255 = 3.9e-3) of the texel value, times the
// lighting; measured: relative RMSE up to 1.8e-3 and worst pixel up to 1.4e-3 of the peak
// (textured.json, BoxTextured, Duck). Bounds: 5e-3 for both (~3x).
constexpr Bounds kBaseLevelTextureBounds{5e-3, 5e-3, 0.005};

// Base-level sampling of a normal-mapped model (DamagedHelmet). The normal texture goes
// through the same fixed-point filter: each component of the perturbed normal is off by up
// to ~1/255, ~4e-3 rad, and the highlight pow(max(dot(r, v), 0), shininess) turns that into a
// relative error of shininess x angle x tan(angle to the peak), percent-level at the edge of
// a highlight. Measured without the normal map: 1.3e-3 RMSE, 8e-4 of the peak; with it but
// without specular: 1.9e-3 and 1.3e-3; with both: 6.5e-3 and 1.0e-2. The metallic-roughness
// texture, sampled per pixel since, passes the same 8-bit filter and feeds the exponent
// (shininess from roughness), which the highlight amplifies like the normal: measured 9.2e-3
// RMSE and 4.4e-2 of the peak at one highlight edge. Bounds: 2e-2 and 6e-2 (2x and 1.4x).
constexpr Bounds kNormalMappedBaseLevelBounds{2e-2, 6e-2, 0.005};

// Textures with their own samplers (trilinear mipmaps: the scene-file default and the glTF
// samples'). GL averages a mip level where the texture is minified, the reference takes the
// bilinear value of the base level at the pixel centre (SPEC 8, by design): where several
// texels fall in one pixel the two disagree by up to the full texel contrast, and faces at
// grazing angles minify even a 4x4 texture. These bounds are not accuracy statements but
// regression guards at 2x to 3x what we measure (docs/accuracy.md); the base-level runs above
// show that the texture lookup itself (orientation, sRGB, UV set) is right. A wrong
// orientation or colour space would give relative RMSE of order 1.
constexpr Bounds kMipmappedCheckerBounds{0.5, 1.0, 0.005};
constexpr Bounds kMipmappedGltfBounds{0.2, 1.0, 0.005};
// DamagedHelmet: 2048^2 textures on ~10000 pixels, minified ~15x; measured 0.42 with
// metallic-roughness sampled per pixel (0.27 with its mean, 0.36 with an earlier framing).
constexpr Bounds kMipmappedHelmetBounds{0.75, 1.0, 0.005};

// ----------------------------------------------------------------------------------------

ChannelImage toChannelImage(const FrameResult& gl, const FrameResult& ids) {
    ChannelImage out;
    out.width = gl.radiance.width;
    out.height = gl.radiance.height;
    const std::size_t n = std::size_t(out.width) * out.height;
    for (const char* c : {"R", "G", "B", "A"}) out.channels.push_back({c, std::vector<float>(n)});
    for (std::size_t p = 0; p < n; ++p)
        for (int c = 0; c < 4; ++c) out.channels[c].values[p] = gl.radiance.pixels[p * 4 + c];
    if (ids.object_ids.size() == n && ids.primitive_ids.size() == n) {
        out.channels.push_back({"object.X", ids.object_ids});
        out.channels.push_back({"primitive.X", ids.primitive_ids});
    }
    return out;
}

std::vector<float>& channel(ChannelImage& image, const std::string& name) {
    for (ImageChannel& c : image.channels)
        if (c.name == name) return c.values;
    ADD_FAILURE() << "no channel " << name;
    static std::vector<float> none;
    return none;
}

// Marks every pixel whose object (in either image) the filter rejects as background in both,
// so compareImages measures only the objects kept.
void keepObjects(ChannelImage& a, ChannelImage& b, const std::function<bool(int)>& keep) {
    std::vector<float>& oa = channel(a, "object.X");
    std::vector<float>& ob = channel(b, "object.X");
    for (std::size_t p = 0; p < oa.size(); ++p) {
        if (keep(int(oa[p])) && keep(int(ob[p]))) continue;
        oa[p] = ob[p] = -1.0f;
    }
}

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

struct Measurement {
    std::string scene;
    double reference_s = 0.0;
    struct PerStrategy {
        const char* strategy;
        ImageMetrics metrics;
        double gl_ms;
        std::string mismatches;  // the first pixels whose visible triangle differs
        double object_mismatch_share;
    };
    std::vector<PerStrategy> runs;
};

void print(const Measurement& m, const char* part) {
    for (const auto& r : m.runs) {
        const ImageMetrics& x = r.metrics;
        const double ratio = x.peak_radiance_b > 0 ? x.max_abs / x.peak_radiance_b : 0.0;
        std::printf("[accuracy] %-26s %-7s %-14s rel_rmse %.3e  max_abs %.3e  peak %.4g  "
                    "max/peak %.3e  coverage %.3f%% (%zu of %zu, objects %.3f%%)  compared %zu  "
                    "ref %.3f s  gl %.1f ms\n",
                    (m.scene + part).c_str(), backendUnderTestName().c_str(), r.strategy,
                    x.relative_rmse, x.max_abs, x.peak_radiance_b, ratio,
                    100.0 * x.coverage_mismatch_share,
                    x.one_sided_pixels + x.triangle_mismatch_pixels,
                    x.surface_pixels + x.one_sided_pixels, 100.0 * r.object_mismatch_share,
                    x.compared_pixels, m.reference_s,
                    r.gl_ms);
    }
    std::fflush(stdout);
}

// The first pixels whose visible triangle differs, for the failure message.
std::string coverageMismatches(const ChannelImage& a, const ChannelImage& b, int limit = 12) {
    const ImageChannel* oa = a.find("object.X");
    const ImageChannel* pa = a.find("primitive.X");
    const ImageChannel* ob = b.find("object.X");
    const ImageChannel* pb = b.find("primitive.X");
    if (!oa || !pa || !ob || !pb) return "no ids";
    std::ostringstream out;
    int shown = 0;
    for (std::size_t p = 0; p < oa->values.size() && shown < limit; ++p) {
        if (oa->values[p] == ob->values[p] && pa->values[p] == pb->values[p]) continue;
        out << " (" << p % a.width << ", " << p / a.width << "): gl " << oa->values[p] << "/"
            << pa->values[p] << " ref " << ob->values[p] << "/" << pb->values[p] << ";";
        ++shown;
    }
    return out.str();
}

// Pixels where either image sees a surface and the visible object differs, over the pixels
// where either sees a surface.
double objectMismatchShare(const ChannelImage& a, const ChannelImage& b) {
    const ImageChannel* oa = a.find("object.X");
    const ImageChannel* ob = b.find("object.X");
    if (!oa || !ob) return 1.0;
    std::size_t surface = 0, differ = 0;
    for (std::size_t p = 0; p < oa->values.size(); ++p) {
        if (oa->values[p] < 0 && ob->values[p] < 0) continue;
        ++surface;
        differ += oa->values[p] != ob->values[p];
    }
    return surface ? double(differ) / double(surface) : 0.0;
}

void expectWithin(const Measurement& m, const Bounds& bounds, const char* part = "") {
    for (const auto& r : m.runs) {
        SCOPED_TRACE(m.scene + part + " with " + r.strategy);
        const ImageMetrics& x = r.metrics;
        EXPECT_EQ(x.nonfinite_a.nan_pixels + x.nonfinite_a.inf_pixels, 0u) << "GL image";
        EXPECT_EQ(x.nonfinite_b.nan_pixels + x.nonfinite_b.inf_pixels, 0u) << "reference";
        EXPECT_EQ(x.nonfinite_excluded_pixels, 0u);
        EXPECT_TRUE(x.has_triangle_ids);
        ASSERT_GT(x.compared_pixels, 0u) << "nothing to compare";
        EXPECT_LE(x.relative_rmse, bounds.relative_rmse);
        EXPECT_LE(x.max_abs, bounds.max_abs_over_peak * x.peak_radiance_b)
            << "max_abs / peak = " << x.max_abs / x.peak_radiance_b;
        EXPECT_LE(x.coverage_mismatch_share, bounds.coverage_share) << r.mismatches;
        EXPECT_LE(r.object_mismatch_share, bounds.object_coverage_share) << r.mismatches;
    }
}

// The images of one scene: the reference and, per strategy, the GL image carrying the ids of
// the deferred-naive G-buffer.
struct Rendered {
    ChannelImage reference;
    double reference_s = 0.0;
    std::vector<std::pair<const char*, ChannelImage>> gl;
    std::vector<double> gl_ms;  // FrameResult::total_ms (includes first-use shader compiles)
};

std::optional<Rendered> renderAll(const Scene& scene) {
    Rendered out;
    const auto start = std::chrono::steady_clock::now();
    auto reference = renderReference(scene, {.cutoff = 0.0, .progress = false, .terms = false});
    out.reference_s = seconds(start);
    if (!reference) {
        ADD_FAILURE() << reference.error().message;
        return std::nullopt;
    }
    out.reference = std::move(*reference);
    const FrameResult deferred = renderOrFail(
        scene, {.strategy = LightingStrategy::DeferredNaive, .cutoff = 0.0, .write_ids = true});
    const FrameResult forward =
        renderOrFail(scene, {.strategy = LightingStrategy::Forward, .cutoff = 0.0});
    if (deferred.radiance.pixels.empty() ||
        forward.radiance.pixels.size() != deferred.radiance.pixels.size())
        return std::nullopt;
    for (const auto& [name, frame] : {std::pair<const char*, const FrameResult*>{"forward", &forward},
                                      {"deferred-naive", &deferred}}) {
        out.gl.emplace_back(name, toChannelImage(*frame, deferred));
        out.gl_ms.push_back(frame->total_ms);
    }
    return out;
}

Measurement compare(const std::string& name, const Rendered& r,
                    const std::function<bool(int)>& keep = {}) {
    Measurement m;
    m.scene = name;
    m.reference_s = r.reference_s;
    for (std::size_t k = 0; k < r.gl.size(); ++k) {
        ChannelImage a = r.gl[k].second;
        ChannelImage b = r.reference;
        if (keep) keepObjects(a, b, keep);
        auto metrics = compareImages(a, b, {.label_a = "gl", .label_b = "reference"});
        if (!metrics) {
            ADD_FAILURE() << metrics.error().message;
            continue;
        }
        m.runs.push_back({r.gl[k].first, *metrics, r.gl_ms[k], coverageMismatches(a, b),
                          objectMismatchShare(a, b)});
    }
    return m;
}

void measureAndCheck(const std::string& name, const Scene& scene, const Bounds& bounds) {
    const auto rendered = renderAll(scene);
    ASSERT_TRUE(rendered.has_value());
    const Measurement m = compare(name, *rendered);
    print(m, "");
    expectWithin(m, bounds);
}

Scene loadOrFail(const fs::path& path) {
    auto scene = loadScene(path, {});
    if (!scene) {
        ADD_FAILURE() << scene.error().message;
        return {};
    }
    return std::move(*scene);
}

Scene accuracyScene(const std::string& file) {
    return loadOrFail(fs::path(GBR_SOURCE_DIR) / "scenes" / "accuracy" / file);
}

// A glTF sample at 160x90, or nullopt (and the test skips) when the samples are absent.
std::optional<Scene> gltfSample(const std::string& relative) {
    const fs::path path = fs::path(GBR_GLTF_SAMPLES) / relative;
    if (!fs::exists(path)) return std::nullopt;
    Scene scene = loadOrFail(path);
    scene.image.width = 160;
    scene.image.height = 90;
    // The framing camera (45 degrees) fits the model to 90% of the frame; 25 degrees from the
    // same eye crops to the middle of the model and gives it ~3x the pixels, so that one
    // edge pixel weighs less in the coverage share.
    scene.camera.fov_y_deg = 25.0;
    // The default rig's key light casts a shadow (SPEC 4.5). These bounds are the shading's, so
    // the shadows are off here, as for the scene files; the key light's shadow is measured
    // against the reference's rays in tests/gl/test_shadow_maps.cpp.
    applyShadowMode(scene, ShadowMode::Off);
    return scene;
}

// The glTF samples come with no lights (the loader adds its default rig: three directional
// lights and an ambient). A point and a spot light near the camera add the other light types
// and a highlight, placed relative to the framed camera so they suit every model's size.
void addCameraLights(Scene& scene) {
    const Camera& c = scene.camera;
    const glm::dvec3 right = glm::normalize(glm::cross(c.forward, c.up));
    const glm::dvec3 up = glm::cross(right, c.forward);
    Light point;
    point.type = LightType::Point;
    point.position = c.position + 0.4 * right + 0.3 * up;
    const double d = glm::length(point.position - c.position) + 1.0;
    point.attenuation = {1.0, 0.0, 1.0 / (d * d)};
    point.intensity = {0.8, 0.7, 0.6};
    scene.lights.push_back(point);
    Light spot;
    spot.type = LightType::Spot;
    spot.position = c.position - 0.3 * right + 0.2 * up;
    spot.direction = c.forward;
    spot.intensity = {0.3, 0.4, 0.6};
    spot.cutoff_deg = 12.0;
    spot.inner_deg = 6.0;
    scene.lights.push_back(spot);
}

// ---------------------------------------------------------------- lights

TEST(Accuracy, DirectionalLights) {
    measureAndCheck("directional.json", accuracyScene("directional.json"), kUntexturedBounds);
}

TEST(Accuracy, PointLightsWithAttenuationAndRangeWindows) {
    measureAndCheck("point.json", accuracyScene("point.json"), kUntexturedBounds);
}

TEST(Accuracy, SpotLightsWithExponentSmoothConeAndRange) {
    measureAndCheck("spot.json", accuracyScene("spot.json"), kUntexturedBounds);
}

// 4096 generated point lights: every pixel sums 4096 float contributions in the same order
// as the reference (SPEC 4 light order), so the summation error grows ~sqrt(N) ulp on
// average; the intensities keep the sum O(1). Same bounds: the measured relative RMSE stays
// well below 1e-5 (docs/accuracy.md).
TEST(Accuracy, ManyGeneratedPointLights) {
    const Scene scene = accuracyScene("many-lights.json");
    ASSERT_GE(scene.lights.size(), 4096u);
    measureAndCheck("many-lights.json", scene, kUntexturedBounds);
}

TEST(Accuracy, ShowcaseScene) {
    Scene scene = builtinShowcaseScene();
    scene.image.width = 160;
    scene.image.height = 90;
    measureAndCheck("showcase (built-in)", scene, kUntexturedBounds);
}

// ---------------------------------------------------------------- materials

// Matte (k_specular 0), shininess 256, shininess 0 (x^0 = 1), emission, toon with 3 and 5
// bands, and two double-sided planes seen from their back and front.
TEST(Accuracy, MaterialKinds) {
    measureAndCheck("materials.json", accuracyScene("materials.json"), kUntexturedBounds);
}

// An alpha-masked material (Material::alpha_mode Mask, not reachable from a scene file
// without a texture): a subdivided plane whose vertex-colour alpha alternates, so the mask
// boundary (interpolated alpha = cutoff) runs through the triangles, over a floor that shows
// through. Pixels on the boundary may be kept by one renderer and discarded by the other
// (float versus double interpolation of alpha): they are coverage mismatches, counted apart.
TEST(Accuracy, AlphaMaskedVertexColours) {
    Scene s = emptyScene(160, 90);
    s.ambient = {0.2, 0.2, 0.2};
    Material masked;
    masked.name = "masked";
    masked.alpha_mode = AlphaMode::Mask;
    masked.alpha_cutoff = 0.5;
    masked.double_sided = true;
    const int mat = addMaterial(s, masked);
    const int floor_mesh = addMesh(s, PrimitiveKind::Plane);
    addInstance(s, floor_mesh, glm::scale(glm::dmat4(1.0), glm::dvec3(8, 1, 8)), 0);
    Mesh grid = makePrimitive(PrimitiveKind::Plane, 6);
    grid.has_vertex_colors = true;
    for (Vertex& v : grid.vertices) {
        const int cx = int(std::floor((v.position.x + 0.5f) * 6.0f + 0.5f));
        const int cz = int(std::floor((v.position.z + 0.5f) * 6.0f + 0.5f));
        v.color = {0.3f + 0.1f * float(cx), 0.9f - 0.1f * float(cz), 0.5f, (cx + cz) % 2 ? 0.1f : 0.95f};
    }
    s.meshes.push_back(grid);
    addInstance(s, int(s.meshes.size()) - 1,
                glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1.0, 0)),
                            glm::radians(70.0), glm::dvec3(1, 0, 0)) *
                    glm::scale(glm::dmat4(1.0), glm::dvec3(2.5, 1, 2.0)),
                mat);
    lookAt(s, {0.3, 1.8, 3.5}, {0, 0.6, 0});
    Light key;
    key.type = LightType::Directional;
    key.direction = glm::normalize(glm::dvec3(-0.3, -1, -0.6));
    key.intensity = {0.9, 0.9, 0.9};
    s.lights.push_back(key);
    Light fill;
    fill.type = LightType::Point;
    fill.position = {0.5, 1.2, 1.5};
    fill.intensity = {0.6, 0.5, 0.4};
    s.lights.push_back(fill);
    // The mask must remove part of the grid: the reference sees the grid on fewer pixels than
    // it would unmasked (otherwise this test would measure nothing about masks).
    auto countGrid = [](const Scene& scene) {
        auto ref = renderReference(scene, {.progress = false, .terms = false});
        if (!ref) return std::size_t(0);
        std::size_t n = 0;
        for (float o : ref->find("object.X")->values) n += o == 1.0f;
        return n;
    };
    Scene unmasked = s;
    unmasked.materials[std::size_t(mat)].alpha_mode = AlphaMode::Opaque;
    const std::size_t masked_pixels = countGrid(s), opaque_pixels = countGrid(unmasked);
    EXPECT_GT(masked_pixels, opaque_pixels / 5);
    EXPECT_LT(masked_pixels, opaque_pixels * 4 / 5);
    measureAndCheck("alpha-mask (in code)", s, kUntexturedBounds);
}

// Transparency is not measured here. Transparent materials against the reference: tests/gl/test_transparency.cpp
// (Transparency.*Reference*), max abs error 7.6e-7 on a scene with sorted, double-sided and
// overlapping transparent surfaces.

// ---------------------------------------------------------------- textures

// Writes the two textures textured.json names into `dir`.
void writeTextures(const fs::path& dir) {
    // 256x256: a checker of 8-texel cells tinted by smooth gradients (minified far away).
    {
        const int n = 256;
        std::vector<std::uint8_t> rgb(std::size_t(n) * n * 3);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const bool on = ((x / 8) + (y / 8)) % 2 == 0;
                std::uint8_t* p = &rgb[(std::size_t(y) * n + x) * 3];
                p[0] = std::uint8_t(on ? 230 : 40 + x / 4);
                p[1] = std::uint8_t(on ? 200 - y / 2 : 60);
                p[2] = std::uint8_t(on ? 90 + (x + y) / 8 : 140);
            }
        ASSERT_NE(stbi_write_png((dir / "accuracy-checker.png").c_str(), n, n, 3, rgb.data(), n * 3), 0);
    }
    // 4x4 smooth colours (magnified on the cube: the base level with GL_LINEAR, like the reference).
    {
        const int n = 4;
        std::vector<std::uint8_t> rgb(std::size_t(n) * n * 3);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                std::uint8_t* p = &rgb[(std::size_t(y) * n + x) * 3];
                p[0] = std::uint8_t(120 + 40 * x);
                p[1] = std::uint8_t(200 - 30 * y);
                p[2] = std::uint8_t(100 + 20 * (x + y));
            }
        ASSERT_NE(stbi_write_png((dir / "accuracy-smooth.png").c_str(), n, n, 3, rgb.data(), n * 3), 0);
    }
}

// Every texture sampled bilinearly at the base level (GL_LINEAR for both filters): what the
// reference does (SPEC 8), so GL must then match it to the fixed-point filtering bound.
void withoutMipmaps(Scene& scene) {
    constexpr int kGlLinear = 0x2601;
    for (Texture& t : scene.textures) t.sampler.min_filter = t.sampler.mag_filter = kGlLinear;
}

// textured.json with its textures, made by the test into a temporary folder (the scene file
// is parsed with that folder as the base of its relative texture paths). Once with the scene
// file's sampler (trilinear mipmaps) and once with base-level bilinear sampling.
TEST(Accuracy, TexturedSceneFile) {
    const fs::path dir = fs::temp_directory_path() / ("gbr-accuracy-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    writeTextures(dir);
    std::ifstream in(fs::path(GBR_SOURCE_DIR) / "tests" / "data" / "accuracy-textured.json");
    std::stringstream text;
    text << in.rdbuf();
    auto scene = parseSceneJson(text.str(), "tests/data/accuracy-textured.json", dir, {});
    ASSERT_TRUE(scene.has_value()) << scene.error().message;
    fs::remove_all(dir);  // the textures are decoded into the scene by now
    ASSERT_EQ(scene->textures.size(), 2u);
    const auto rendered = renderAll(*scene);
    ASSERT_TRUE(rendered.has_value());
    // The whole image, then (printed for the docs) object 0, the checker plane, minified
    // towards the horizon, and object 1, the cube with the 4x4 texture, mostly magnified.
    const Measurement all = compare("textured.json", *rendered);
    print(all, "");
    print(compare("textured.json", *rendered, [](int o) { return o == 0; }), " plane");
    print(compare("textured.json", *rendered, [](int o) { return o == 1; }), " cube");
    expectWithin(all, kMipmappedCheckerBounds);

    withoutMipmaps(*scene);
    const auto base_level = renderAll(*scene);
    ASSERT_TRUE(base_level.has_value());
    const Measurement no_mip = compare("textured.json", *base_level);
    print(no_mip, " no-mip");
    expectWithin(no_mip, kBaseLevelTextureBounds, " no-mip");
}

// ---------------------------------------------------------------- glTF samples

// Measures a sample as the file samples its textures and, with `base_level` bounds, once more
// with every texture sampled bilinearly at the base level (one load for both).
void measureGltf(const std::string& relative, const Bounds& bounds,
                 std::optional<Bounds> base_level = std::nullopt) {
    auto scene = gltfSample(relative);
    if (!scene) GTEST_SKIP() << "glTF sample " << relative << " not found in " GBR_GLTF_SAMPLES;
    addCameraLights(*scene);
    measureAndCheck(relative, *scene, bounds);
    if (!base_level) return;
    ASSERT_FALSE(scene->textures.empty());
    withoutMipmaps(*scene);
    measureAndCheck(relative + " no-mip", *scene, *base_level);
}

TEST(Accuracy, GltfBox) { measureGltf("Box/Box.glb", kUntexturedBounds); }

TEST(Accuracy, GltfMetalRoughSpheresNoTextures) {
    measureGltf("MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb",
                kSubPixelTriangleBounds);
}

TEST(Accuracy, GltfBoxTextured) {
    measureGltf("BoxTextured/BoxTextured.glb", kMipmappedGltfBounds, kBaseLevelTextureBounds);
}

TEST(Accuracy, GltfDuck) {
    measureGltf("Duck/Duck.glb", kMipmappedGltfBounds, kBaseLevelTextureBounds);
}

// Base colour, emissive and normal textures of 2048^2 on a model ~90 pixels high: minified
// ~15x, so mipmapping dominates the difference (all four textures, metallic-roughness
// included, are sampled per pixel).
TEST(Accuracy, GltfDamagedHelmet) {
    measureGltf("DamagedHelmet/DamagedHelmet.glb", kMipmappedHelmetBounds,
                kNormalMappedBaseLevelBounds);
}

// ---------------------------------------------------------------- every scene file

// Every scene in scenes/ (scenes/*.json, found at run time, so a new scene joins the suite by
// being added), at 160x90 (all of them are 16:9), under the untextured bounds: none samples a
// texture (the test fails and asks for bounds if one does).
//
// Transparent surfaces: the pixels a transparent surface changes in the reference (the
// reference with and without the transparent instances) are measured apart, under their own
// bounds below, and left out of the opaque metrics, which keep the untextured bounds. Under
// toon-glass.json's glass (a double-sided sphere and cube, opacity 0.35) the cube's bottom
// face lies in the floor's plane: before issue 23 item 12 the reference composited it
// wherever its t rounded below the floor's (salt-and-pepper) and GL wherever its depth did (a
// triangle of the face), 0.084 apart (8% of the peak; 611 pixels under glass at 160x90, 193
// over 1/255 at 480x270). Both now put a transparent surface within SPEC 4.1's position
// precision of the opaque one behind it (docs/accuracy.md, "Coplanar hits").
// What remains is the glass's own float shading against the reference's double: measured
// 1.2e-6 max abs at 160x90 (0.084 before); 5e-4 leaves room for a pixel like the one where
// `gbr diff` at 480x270 finds the largest difference, 2.1e-4, inside the sphere.
constexpr double kUnderTransparencyMaxAbs = 5e-4;
// Pixels under transparency whose colour differs by more than 1/255 (one 8-bit step at
// exposure 1): the coplanar case made 193 at 480x270; none is expected, one or two allowed
// for a sphere pixel whose float and double shading straddle an outline threshold.
constexpr std::size_t kMaxUnderTransparencyOver8Bit = 2;

// The toon outline (SPEC 4.2) is applied by the GL pass for deferred-naive and by the
// reference from its own distances and normals by the same rule (util/outline_rule.h,
// reference/outline.h); forward draws no outline (the plan warns), so forward is compared
// with the reference of the scene without it. An outline pixel is exactly the outline colour
// on both sides (one float rounding of the same double), so which pixels are outlined is
// read off the colour. The rule is a set of thresholds; where a second difference of
// 1 / distance or a normal's angle lies within float rounding of its threshold, GL (float,
// depth from a 32-bit reversed-Z buffer) and the reference (double) decide differently, and
// a pixel next to a coverage mismatch (a silhouette pixel one side sees and the other does
// not) sees a different neighbour. Such a pixel is the outline colour on one side and lit
// on the other: an error of the whole outline contrast, so these pixels are counted apart,
// bounded by kMaxOutlineMismatchPixels, and left out of the shading metrics.
// Measured at 160x90: see docs/accuracy.md.
constexpr std::size_t kMaxOutlineMismatchPixels = 8;

std::vector<fs::path> sceneFiles() {
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(GBR_SOURCE_DIR) / "scenes"))
        if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

bool isOutlineColour(const ChannelImage& image, std::size_t p, const glm::vec3& colour) {
    return image.channels[0].values[p] == colour.r && image.channels[1].values[p] == colour.g &&
           image.channels[2].values[p] == colour.b;
}

class SceneFileAccuracy : public ::testing::TestWithParam<fs::path> {};

TEST_P(SceneFileAccuracy, AgreesWithItsReference) {
    const fs::path path = GetParam();
    const std::string name = path.filename().string();
    Scene scene = loadOrFail(path);
    ASSERT_FALSE(scene.instances.empty()) << name;
    ASSERT_TRUE(scene.textures.empty())
        << name << " samples textures: give it the texture bounds of this file, not the untextured ones";
    scene.image.width = 160;
    scene.image.height = 90;
    // These bounds are the shading's; a shadow map's misclassified edge pixels (and a pcf map's
    // soft edges, which the exact rays do not have) are measured apart, against the
    // reference's rays, in tests/gl/test_shadow_maps.cpp. So a scene's shadows are off here.
    applyShadowMode(scene, ShadowMode::Off);

    auto rendered = renderAll(scene);
    ASSERT_TRUE(rendered.has_value());
    Rendered& r = *rendered;
    std::size_t outline_pixels = 0, outline_mismatches = 0;
    std::string mismatch_list;
    // The pixels a transparent surface changes in the reference (see the comment above).
    std::vector<bool> under_transparency(std::size_t(scene.image.width) * scene.image.height, false);
    if (std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material& m) { return m.transparent(); })) {
        Scene opaque_only = scene;
        std::erase_if(opaque_only.instances, [&](const Instance& i) {
            return scene.materials[std::size_t(std::max(0, i.material(scene.meshes)))].transparent();
        });
        auto bare = renderReference(opaque_only, {.cutoff = 0.0, .progress = false, .terms = false});
        ASSERT_TRUE(bare.has_value()) << bare.error().message;
        for (std::size_t p = 0; p < under_transparency.size(); ++p)
            for (int c = 0; c < 3; ++c)
                under_transparency[p] = under_transparency[p] || bare->channels[c].values[p] != r.reference.channels[c].values[p];
        double worst = 0.0;
        std::size_t worst_p = 0, count = 0, over_8bit = 0;
        for (std::size_t p = 0; p < under_transparency.size(); ++p) {
            if (!under_transparency[p]) continue;
            ++count;
            double pixel_worst = 0.0;
            for (int c = 0; c < 3; ++c)
                pixel_worst = std::max(pixel_worst, std::abs(double(r.gl[1].second.channels[c].values[p]) -
                                                             r.reference.channels[c].values[p]));
            over_8bit += pixel_worst > 1.0 / 255.0;
            if (pixel_worst > worst) worst = pixel_worst, worst_p = p;
        }
        std::printf("[accuracy] %-26s under transparency: %zu pixels, %zu over 1/255 (bound %zu), "
                    "max abs %.3e (bound %.0e) at (%zu, %zu): gl %.6g %.6g %.6g ref %.6g %.6g %.6g\n",
                    name.c_str(), count, over_8bit, kMaxUnderTransparencyOver8Bit, worst, kUnderTransparencyMaxAbs,
                    worst_p % scene.image.width, worst_p / scene.image.width,
                    r.gl[1].second.channels[0].values[worst_p], r.gl[1].second.channels[1].values[worst_p],
                    r.gl[1].second.channels[2].values[worst_p], r.reference.channels[0].values[worst_p],
                    r.reference.channels[1].values[worst_p], r.reference.channels[2].values[worst_p]);
        EXPECT_LE(over_8bit, kMaxUnderTransparencyOver8Bit) << name << ": pixels under transparency over 1/255";
        EXPECT_LE(worst, kUnderTransparencyMaxAbs) << name << ": under transparency";
    }
    // Left out of the opaque metrics: ids -1 on both sides of every comparison.
    auto dropUnderTransparency = [&](ChannelImage& a, ChannelImage& b) {
        std::vector<float>& oa = channel(a, "object.X");
        std::vector<float>& ob = channel(b, "object.X");
        for (std::size_t p = 0; p < oa.size(); ++p)
            if (under_transparency[p]) oa[p] = ob[p] = -1.0f;
    };
    if (scene.image.outline) {
        // Forward draws no outline: its reference is the scene without one.
        Scene plain = scene;
        plain.image.outline.reset();
        auto reference_plain = renderReference(plain, {.cutoff = 0.0, .progress = false, .terms = false});
        ASSERT_TRUE(reference_plain.has_value()) << reference_plain.error().message;
        ASSERT_EQ(std::string(r.gl[0].first), "forward");
        const glm::vec3 colour(scene.image.outline->color);
        ChannelImage& gl = r.gl[1].second;  // deferred-naive, with the outline pass
        ChannelImage& ref = r.reference;
        std::vector<float>& ogl = channel(gl, "object.X");
        std::vector<float>& oref = channel(ref, "object.X");
        for (std::size_t p = 0; p < ogl.size(); ++p) {
            const bool in_gl = isOutlineColour(gl, p, colour), in_ref = isOutlineColour(ref, p, colour);
            outline_pixels += in_ref;
            if (in_gl == in_ref) continue;
            ++outline_mismatches;
            if (outline_mismatches <= 12)
                mismatch_list += " (" + std::to_string(p % gl.width) + ", " + std::to_string(p / gl.width) +
                                 "): " + (in_gl ? "gl" : "reference") + " outlined;";
            // Counted apart and left out of the shading metrics of this strategy.
            ogl[p] = oref[p] = -1.0f;
        }
        // The forward image against the plain reference (its own copy of the ids).
        Rendered forward_only;
        forward_only.reference = std::move(*reference_plain);
        forward_only.reference_s = r.reference_s;
        forward_only.gl.push_back(r.gl[0]);
        forward_only.gl_ms.push_back(r.gl_ms[0]);
        dropUnderTransparency(forward_only.gl[0].second, forward_only.reference);
        const Measurement mf = compare(name + " (no outline)", forward_only);
        print(mf, "");
        expectWithin(mf, kUntexturedBounds);
        Rendered deferred_only;
        deferred_only.reference = r.reference;
        deferred_only.reference_s = r.reference_s;
        deferred_only.gl.push_back(r.gl[1]);
        deferred_only.gl_ms.push_back(r.gl_ms[1]);
        dropUnderTransparency(deferred_only.gl[0].second, deferred_only.reference);
        const Measurement md = compare(name, deferred_only);
        print(md, "");
        std::printf("[accuracy] %-26s outline: %zu reference pixels, %zu differ (bound %zu)%s\n", name.c_str(),
                    outline_pixels, outline_mismatches, kMaxOutlineMismatchPixels, mismatch_list.c_str());
        std::fflush(stdout);
        expectWithin(md, kUntexturedBounds);
        EXPECT_GT(outline_pixels, 0u) << name << ": the reference draws no outline";
        EXPECT_LE(outline_mismatches, kMaxOutlineMismatchPixels) << name << ":" << mismatch_list;
        return;
    }
    for (auto& [strategy, image] : r.gl) dropUnderTransparency(image, r.reference);
    const Measurement m = compare(name, r);
    print(m, "");
    expectWithin(m, kUntexturedBounds);
}

std::string sceneTestName(const ::testing::TestParamInfo<fs::path>& info) {
    std::string n = info.param.stem().string();
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneFileAccuracy, ::testing::ValuesIn(sceneFiles()), sceneTestName);

TEST(Accuracy, SceneFilesAreAllInTheSuite) {
    // The suite above is built from the folder itself; this guards against the folder moving.
    const std::vector<fs::path> files = sceneFiles();
    EXPECT_GE(files.size(), 8u);
    EXPECT_NE(std::find(files.begin(), files.end(), fs::path(GBR_SOURCE_DIR) / "scenes" / "toon-glass.json"),
              files.end());
}

}  // namespace
}  // namespace gbr::test
