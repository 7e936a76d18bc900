// The Khronos glTF sample models (../shared/gltf-samples, see its README) rendered headless,
// and properties of the rendered images stated independently of the importer and renderer:
// from the models' descriptions, their JSON, or a second render of the same file with one
// input changed (the MASK materials forced to OPAQUE, the file's camera replaced).
//
// Images are small (kWidth x kHeight) so the whole file stays fast on a software rasteriser.
// No test here compares exact pixel values: that is test_analytic_pixels.cpp's job. The
// thresholds below are shares of pixels with a written reason each.
#include "support/gl_test_support.h"

#include "scene/scene_loader.h"
#include "util/pi.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace gbr::test {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 128;
constexpr int kHeight = 72;

fs::path samplesDir() { return fs::path(GBR_GLTF_SAMPLES); }

// Skips (not passes) a test when the samples are not beside the checkout.
#define GBR_REQUIRE_SAMPLES()                                                                \
    do {                                                                                     \
        if (!fs::is_directory(samplesDir()))                                                 \
            GTEST_SKIP() << "glTF sample models not found at " << samplesDir()               \
                         << "; these tests need ../shared/gltf-samples beside the checkout"; \
    } while (0)

// Loads a sample through the same entry point as `gbr render FILE` and sets the small size.
Scene loadSample(const std::string& model, const std::string& file) {
    auto scene = loadScene(samplesDir() / model / file, LoadOptions{});
    if (!scene) {
        ADD_FAILURE() << scene.error().message;
        return {};
    }
    scene->image.width = kWidth;
    scene->image.height = kHeight;
    return std::move(*scene);
}

bool covered(const ImageRGBA& image, int i, int j) { return image.at(i, j)[3] > 0.0f; }

double coveredShare(const ImageRGBA& image) {
    std::size_t n = 0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) n += covered(image, i, j);
    return double(n) / (double(image.width) * image.height);
}

std::size_t nonFiniteValues(const ImageRGBA& image) {
    return std::size_t(std::count_if(image.pixels.begin(), image.pixels.end(),
                                     [](float v) { return !std::isfinite(v); }));
}

// Pixels whose RGBA differs by more than `tol` in some channel (1e-4: far above float noise
// between two renders of the same geometry, far below any visible change).
std::size_t differingPixels(const ImageRGBA& a, const ImageRGBA& b, float tol = 1e-4f) {
    if (a.width != b.width || a.height != b.height) return std::size_t(-1);
    std::size_t n = 0;
    for (std::size_t p = 0; p < a.pixels.size(); p += 4)
        for (int c = 0; c < 4; ++c)
            if (std::abs(a.pixels[p + c] - b.pixels[p + c]) > tol) {
                ++n;
                break;
            }
    return n;
}

// Every .gltf / .glb in each sample folder.
std::vector<fs::path> sampleFiles() {
    std::vector<fs::path> files;
    for (const auto& dir : fs::directory_iterator(samplesDir())) {
        if (!dir.is_directory()) continue;
        for (const auto& f : fs::directory_iterator(dir.path())) {
            const std::string ext = f.path().extension().string();
            if (ext == ".gltf" || ext == ".glb") files.push_back(f.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Models that legitimately fail to load, with (a part of) the message docs/gltf.md documents.
// None does today: every sample is supported or degrades with a warning.
const std::map<std::string, std::string> kDocumentedFailures = {};

// Models whose default view legitimately covers little of the image. Everything else must
// cover more than 2% of the pixels: the framing camera (docs/gltf.md, Cameras) fits the model
// to 90% of the frame, so even one triangle (Triangle.gltf) covers ~21%; 2% catches a model
// that is lost, culled away or drawn as a speck.
// (None at present: the default camera looks from 20 degrees above, so even TwoSidedPlane,
// a plane in XZ, is seen at an angle.)
const std::map<std::string, double> kMinCoverage = {};

TEST(GltfRender, EverySampleModelRendersWithCoverageAndFiniteValues) {
    GBR_REQUIRE_SAMPLES();
    const std::vector<fs::path> files = sampleFiles();
    ASSERT_FALSE(files.empty()) << "no .gltf/.glb under " << samplesDir();
    for (const fs::path& file : files) {
        const std::string model = file.stem().string();
        SCOPED_TRACE(file.string());
        auto scene = loadScene(file, LoadOptions{});
        if (const auto failure = kDocumentedFailures.find(model); failure != kDocumentedFailures.end()) {
            ASSERT_FALSE(scene.has_value()) << model << " now loads: update kDocumentedFailures";
            EXPECT_NE(scene.error().message.find(failure->second), std::string::npos)
                << scene.error().message;
            continue;
        }
        ASSERT_TRUE(scene.has_value()) << scene.error().message;
        scene->image.width = kWidth;
        scene->image.height = kHeight;
        const FrameResult frame = renderOrFail(*scene);
        ASSERT_EQ(frame.radiance.width, kWidth);
        ASSERT_EQ(frame.radiance.height, kHeight);
        EXPECT_EQ(nonFiniteValues(frame.radiance), 0u);
        const auto min = kMinCoverage.find(model);
        const double share = coveredShare(frame.radiance);
        if (std::getenv("GBR_TEST_PRINT")) std::printf("COVERAGE %s %.4f\n", model.c_str(), share);
        EXPECT_GE(share, min != kMinCoverage.end() ? min->second : 0.02)
            << model << " covers " << share * 100 << "% of the image";
        EXPECT_LE(share, 1.0);
    }
}

// Hue in degrees [0, 360) of a linear RGB colour, or -1 when it is too grey or too dark to
// have one that means anything (saturation (max - min) / max below 0.25, or max below 0.02).
double hueDeg(const float* rgb) {
    const double r = rgb[0], g = rgb[1], b = rgb[2];
    const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
    if (hi < 0.02 || (hi - lo) / hi < 0.25) return -1.0;
    const double d = hi - lo;
    double h = hi == r ? std::fmod((g - b) / d, 6.0) : hi == g ? (b - r) / d + 2.0 : (r - g) / d + 4.0;
    h *= 60.0;
    return h < 0.0 ? h + 360.0 : h;
}

// The number of 30-degree hue bins holding at least 2% of the covered pixels (so a few
// blended edge pixels cannot count as a hue of their own).
int distinctHues(const ImageRGBA& image) {
    std::vector<int> bins(12, 0);
    int n = 0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            if (!covered(image, i, j)) continue;
            ++n;
            const double h = hueDeg(image.at(i, j));
            if (h >= 0.0) ++bins[std::size_t(std::min(11, int(h / 30.0)))];
        }
    return int(std::count_if(bins.begin(), bins.end(), [&](int c) { return c > n / 50; }));
}

// BoxVertexColors' README: the box's vertex colours vary over its faces. Under the white
// default light (and white ambient) a surface's hue is its base colour's, so several clearly
// different hues must show. Box.glb (one uniform material, same lighting) is the control:
// it shows at most two, so the measure does not count shading or specular as hues.
TEST(GltfRender, BoxVertexColorsShowsItsVertexColours) {
    GBR_REQUIRE_SAMPLES();
    const Scene coloured = loadSample("BoxVertexColors", "BoxVertexColors.glb");
    const FrameResult frame = renderOrFail(coloured);
    ASSERT_GT(coveredShare(frame.radiance), 0.02);
    const int hues = distinctHues(frame.radiance);
    if (std::getenv("GBR_TEST_PRINT")) std::printf("HUES %d\n", hues);
    EXPECT_GE(hues, 3);

    const Scene plain = loadSample("Box", "Box.glb");
    EXPECT_LE(distinctHues(renderOrFail(plain).radiance), 2) << "the control should be one hue";
}

// Sets a camera looking at the origin from `eye` with a light travelling from the eye's side,
// and no ambient: a pixel is non-black only where diffuse or specular light reaches it.
void viewWithHeadLight(Scene& s, glm::dvec3 eye, glm::dvec3 up) {
    s.camera = Camera{};
    lookAt(s, eye, {0.0, 0.0, 0.0}, up);
    s.ambient = glm::dvec3(0.0);
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::normalize(-eye + 0.2 * up);  // slightly off the view axis
    s.lights = {light};
}

// Lit pixels: covered with a luminance clearly above black (an 8-bit step is 1/255 ~ 0.004).
double litShare(const ImageRGBA& image) {
    std::size_t n = 0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            const float* p = image.at(i, j);
            n += p[3] > 0.0f && 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2] > 0.01f;
        }
    return double(n) / (double(image.width) * image.height);
}

// TwoSidedPlane is a doubleSided square in the XZ plane with normal +y (its JSON). Seen from
// above and from below, each time with the light on the viewer's side and no ambient, it must
// be covered (not back-face culled) and lit (the normal flipped to face the viewer, SPEC 4)
// from both sides. The control: the same material made single-sided is culled from below.
TEST(GltfRender, TwoSidedPlaneIsLitFromBothSides) {
    GBR_REQUIRE_SAMPLES();
    const Scene loaded = loadSample("TwoSidedPlane", "TwoSidedPlane.gltf");
    ASSERT_FALSE(loaded.instances.empty());

    Scene above = loaded;
    viewWithHeadLight(above, {0.0, 2.0, 0.2}, {0.0, 0.0, -1.0});
    const double lit_above = litShare(renderOrFail(above).radiance);
    Scene below = loaded;
    viewWithHeadLight(below, {0.0, -2.0, 0.2}, {0.0, 0.0, -1.0});
    const double lit_below = litShare(renderOrFail(below).radiance);
    // The 2 m square at 2 m under a 60 degree field of view fills ~40% of a 16:9 image; most
    // of its texels are far from black.
    if (std::getenv("GBR_TEST_PRINT")) std::printf("LIT %.4f %.4f\n", lit_above, lit_below);
    EXPECT_GT(lit_above, 0.15) << "front side";
    EXPECT_GT(lit_below, 0.15) << "back side";
    // Both sides see the same texture under the same light angle: similar lit areas.
    EXPECT_NEAR(lit_above, lit_below, 0.05);

    for (Material& m : below.materials) m.double_sided = false;
    EXPECT_LT(coveredShare(renderOrFail(below).radiance), 0.001) << "single-sided control";
}

// AlphaBlendModeTest: the MASK row's quads have alpha gradients (its README), so alphaCutoff
// discards part of each quad. Render once as loaded and once with the MASK materials forced
// to OPAQUE, with object ids: inside the forced-opaque silhouette of the MASK quads (pixels
// whose visible object is one of them), the MASK render must show something else (the bed
// behind, or background) in a clear share of pixels, and still show the quads elsewhere.
TEST(GltfRender, AlphaBlendModeTestMaskRowHasHoles) {
    GBR_REQUIRE_SAMPLES();
    const Scene masked = loadSample("AlphaBlendModeTest", "AlphaBlendModeTest.glb");
    Scene opaque = masked;
    std::set<int> mask_objects;
    for (const Instance& inst : masked.instances) {
        const int m = inst.material(masked.meshes);
        if (m >= 0 && masked.materials[std::size_t(m)].alpha_mode == AlphaMode::Mask)
            mask_objects.insert(inst.object);
    }
    ASSERT_GE(mask_objects.size(), 3u) << "MatCutoff25, MatCutoff75, MatCutoffDefault";
    for (Material& m : opaque.materials)
        if (m.alpha_mode == AlphaMode::Mask) m.alpha_mode = AlphaMode::Opaque;

    RenderOptions options;
    options.write_ids = true;
    const FrameResult with_mask = renderOrFail(masked, options);
    const FrameResult without = renderOrFail(opaque, options);
    ASSERT_EQ(with_mask.object_ids.size(), std::size_t(kWidth) * kHeight);
    ASSERT_EQ(without.object_ids.size(), with_mask.object_ids.size());

    EXPECT_GT(differingPixels(with_mask.radiance, without.radiance), 0u);
    std::size_t silhouette = 0, holes = 0, kept = 0;
    for (std::size_t p = 0; p < without.object_ids.size(); ++p) {
        if (!mask_objects.count(int(without.object_ids[p]))) continue;
        ++silhouette;
        if (mask_objects.count(int(with_mask.object_ids[p]))) ++kept; else ++holes;
    }
    if (std::getenv("GBR_TEST_PRINT"))
        std::printf("MASK silhouette %zu holes %zu kept %zu\n", silhouette, holes, kept);
    ASSERT_GT(silhouette, 50u) << "the MASK quads should be visible at this size";
    // The gradients run from alpha 0 to 1 over each quad, and the cutoffs are 0.25, 0.5 and
    // 0.75: about half of the silhouette is discarded. 10% either way is a loose bound that
    // still rules out "no holes" and "nothing kept".
    EXPECT_GT(double(holes) / silhouette, 0.10) << holes << " holes in " << silhouette;
    EXPECT_GT(double(kept) / silhouette, 0.10) << kept << " kept of " << silhouette;
}

// Cameras.gltf places a perspective camera (yfov 0.7 rad, node translation (0.5, 0.5, 3),
// no rotation: looking along -Z) before an orthographic one; the first is used (SPEC 3).
TEST(GltfRender, CamerasUsesTheFilesCamera) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = loadSample("Cameras", "Cameras.gltf");
    const Camera defaults;
    EXPECT_NE(s.camera.position, defaults.position);
    EXPECT_EQ(s.camera.projection, Projection::Perspective);
    EXPECT_NEAR(s.camera.position.x, 0.5, 1e-9);
    EXPECT_NEAR(s.camera.position.y, 0.5, 1e-9);
    EXPECT_NEAR(s.camera.position.z, 3.0, 1e-9);
    EXPECT_NEAR(s.camera.fov_y_deg, 0.7 * 180.0 / kPi, 1e-6);
    EXPECT_NEAR(s.camera.forward.z, -1.0, 1e-9);

    const FrameResult with_file_camera = renderOrFail(s);
    EXPECT_GT(coveredShare(with_file_camera.radiance), 0.02);
    Scene other = s;
    other.camera = defaults;
    const FrameResult with_default_camera = renderOrFail(other);
    // Different views of one unit square: a large share of pixels changes.
    EXPECT_GT(differingPixels(with_file_camera.radiance, with_default_camera.radiance),
              std::size_t(kWidth * kHeight / 50));
}

// BLEND materials render (AlphaBlendModeTest's TestBlend and DecalBlend). Only coverage is
// asserted: the image with them differs from the image without them, over a clear share of
// pixels, and stays finite; how they composite is test_transparency.cpp's subject.
TEST(GltfRender, BlendMaterialsRender) {
    GBR_REQUIRE_SAMPLES();
    const Scene all = loadSample("AlphaBlendModeTest", "AlphaBlendModeTest.glb");
    Scene no_blend = all;
    no_blend.instances.clear();
    for (const Instance& inst : all.instances) {
        const int m = inst.material(all.meshes);
        if (m < 0 || all.materials[std::size_t(m)].alpha_mode != AlphaMode::Blend)
            no_blend.instances.push_back(inst);
    }
    ASSERT_LT(no_blend.instances.size(), all.instances.size()) << "the file has BLEND materials";
    const FrameResult with_blend = renderOrFail(all);
    const FrameResult without_blend = renderOrFail(no_blend);
    EXPECT_EQ(nonFiniteValues(with_blend.radiance), 0u);
    // The TestBlend quad alone is one of five quads of the row: well over 0.5% of the image.
    EXPECT_GT(differingPixels(with_blend.radiance, without_blend.radiance),
              std::size_t(kWidth * kHeight / 200));
}

}  // namespace
}  // namespace gbr::test
