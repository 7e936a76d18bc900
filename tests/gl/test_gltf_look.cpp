// What a user sees when rendering a Khronos sample without any option (SPEC 3):
// the framing camera fills most of the frame with the model, centred, and the default rig
// lights it so that it reads clearly against the neutral background. Measured on the
// rendered images of every sample in ../shared/gltf-samples, with the figures of
// scripts/gltf_look_figures.py (the same definitions; docs/gltf.md has the table):
//
//   fill    the covered pixels' bounding box, as a share of the image width or height,
//           whichever is larger (how far across the frame the model reaches)
//   centre  that box's centre from the image centre, as a share of the shorter side
//   median  median over covered pixels of the PNG's value (sRGB, clamp tonemap, exposure 1)
//           of the pixel's largest channel
//   black   covered pixels whose 8-bit PNG value is 0 in every channel
//
// A naive default (one frontal light, a bounding-sphere fit to the vertical field of view)
// measures fill 0.31..0.69, centre up to 0.11 and medians down to 0.21 at 320x180.
#include "support/gl_test_support.h"

#include "image/tonemap.h"
#include "scene/camera_choice.h"
#include "scene/default_rig.h"
#include "scene/framing.h"
#include "scene/scene_loader.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

namespace gbr::test {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 192;
constexpr int kHeight = 108;

// The framing camera puts the model's extreme vertices at kFramingFill (0.9) of the way from
// the centre to the frame's edge on its limiting axis, so the covered box spans 0.9 of that
// side. 0.8 leaves a pixel or two of rasterisation at either end (1/108 = 0.009 per pixel)
// and thin parts (the MeshPrimitiveModes lines are skipped, a triangle's tip covers no pixel
// centre) while failing that naive framing, under which every sample without a camera
// measures 0.47..0.69.
constexpr double kMinFill = 0.8;
// The fit centres the model's projection exactly (tests/unit/test_framing_camera.cpp); on pixels
// the box's centre moves by up to a pixel (0.009 of the short side) per side.
constexpr double kMaxCentreOffset = 0.02;
// The bound: a median covered pixel at 0.35 in sRGB reads as a clearly lit surface against
// the 0.25 background.
constexpr double kMinMedian = 0.35;

// Below kMinMedian for a reason outside the framing and the lights, stated, printed, and not
// asserted: none since the rig's environment for metals (docs/gltf.md, "Metals under the
// rig"). DamagedHelmet, mostly metal (its metallicRoughness texture averages metallic 0.64),
// was exempt: with no diffuse term and Phong's highlights only where a light's mirror
// direction meets the eye, its median was 0.21 at 192x108; it must now pass like the others.
const std::map<std::string, std::string> kDimForAnotherReason = {};

struct Look {
    double fill = 0, centre = 0, median = 0;
    std::size_t covered = 0, black = 0;
};

Look measure(const ImageRGBA& image) {
    Look look;
    int x0 = image.width, x1 = -1, y0 = image.height, y1 = -1;
    std::vector<double> values;
    const ToneMapping png;  // clamp at exposure 1: what `gbr render x.png` writes
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            const float* p = image.at(i, j);
            if (!(p[3] > 0.0f)) continue;
            x0 = std::min(x0, i), x1 = std::max(x1, i), y0 = std::min(y0, j), y1 = std::max(y1, j);
            const double top = std::max({p[0], p[1], p[2]});
            values.push_back(srgbEncode(toneMap(top, png)));
            look.black += encodeDisplay8(top, png) == 0;
        }
    look.covered = values.size();
    if (values.empty()) return look;
    const double w = double(x1 - x0 + 1) / image.width, h = double(y1 - y0 + 1) / image.height;
    look.fill = std::max(w, h);
    const double cx = 0.5 * (x0 + x1 + 1) - 0.5 * image.width, cy = 0.5 * (y0 + y1 + 1) - 0.5 * image.height;
    look.centre = std::sqrt(cx * cx + cy * cy) / std::min(image.width, image.height);
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    look.median = values[values.size() / 2];
    return look;
}

std::vector<fs::path> sampleFiles() {
    std::vector<fs::path> files;
    const fs::path dir(GBR_GLTF_SAMPLES);
    if (!fs::is_directory(dir)) return files;
    for (const auto& folder : fs::directory_iterator(dir))
        if (folder.is_directory())
            for (const auto& f : fs::directory_iterator(folder.path()))
                if (f.path().extension() == ".gltf" || f.path().extension() == ".glb") files.push_back(f.path());
    std::sort(files.begin(), files.end());
    return files;
}

// As `gbr render FILE --size 192x108 [--camera CHOICE]` sets the scene up.
Scene loadForRender(const fs::path& file, const std::string& camera) {
    auto scene = loadScene(file, LoadOptions{});
    if (!scene) {
        ADD_FAILURE() << scene.error().message;
        return {};
    }
    scene->image.width = kWidth;
    scene->image.height = kHeight;
    if (auto ok = chooseCamera(*scene, camera, /*keep_size=*/true); !ok) ADD_FAILURE() << ok.error().message;
    return std::move(*scene);
}

void print(const char* what, const std::string& model, const Look& l) {
    if (std::getenv("GBR_TEST_PRINT"))
        std::printf("[look] %-8s %-32s fill %.2f centre %.3f median %.2f black %zu of %zu\n", what,
                    model.c_str(), l.fill, l.centre, l.median, l.black, l.covered);
}

// The framing camera (what a file without a camera gets, and --camera auto) on every sample,
// lit by the default rig (none of the samples has KHR_lights_punctual lights).
TEST(GltfLook, FramingCameraFillsCentresAndTheRigLightsEverySample) {
    const std::vector<fs::path> files = sampleFiles();
    if (files.empty()) GTEST_SKIP() << "glTF sample models not found at " GBR_GLTF_SAMPLES;
    for (const fs::path& file : files) {
        const std::string model = file.stem().string();
        SCOPED_TRACE(model);
        const Scene scene = loadForRender(file, "auto");
        ASSERT_TRUE(scene.default_lights) << "a sample with its own lights: the rig is not what is measured";
        const FrameResult frame = renderOrFail(scene);
        const Look look = measure(frame.radiance);
        print("auto", model, look);
        ASSERT_GT(look.covered, 0u);
        EXPECT_GE(look.fill, kMinFill);
        EXPECT_LE(look.centre, kMaxCentreOffset);
        EXPECT_EQ(look.black, 0u) << "covered pixels that the PNG shows black";
        if (const auto dim = kDimForAnotherReason.find(model); dim != kDimForAnotherReason.end()) {
            if (std::getenv("GBR_TEST_PRINT"))
                std::printf("[look] %s median %.2f not asserted: %s\n", model.c_str(), look.median,
                            dim->second.c_str());
            continue;
        }
        EXPECT_GE(look.median, kMinMedian);
    }
}

// With no option, files with a camera use it (their author's framing is not measured), but
// the rig still lights every one of them clearly.
TEST(GltfLook, DefaultViewOfEverySampleIsLitClearly) {
    const std::vector<fs::path> files = sampleFiles();
    if (files.empty()) GTEST_SKIP() << "glTF sample models not found at " GBR_GLTF_SAMPLES;
    std::size_t with_camera = 0;
    for (const fs::path& file : files) {
        const std::string model = file.stem().string();
        SCOPED_TRACE(model);
        const Scene scene = loadForRender(file, "");
        with_camera += !scene.cameras.empty();
        EXPECT_EQ(scene.framing_camera, scene.cameras.empty());
        const Look look = measure(renderOrFail(scene).radiance);
        print("default", model, look);
        ASSERT_GT(look.covered, 0u);
        EXPECT_EQ(look.black, 0u);
        if (!kDimForAnotherReason.contains(model)) {
            EXPECT_GE(look.median, kMinMedian);
        }
        if (scene.framing_camera) {
            EXPECT_GE(look.fill, kMinFill);
        }
    }
    EXPECT_GE(with_camera, 2u) << "Cameras and Duck place cameras: the file's own camera is tested";
}

// The background of a glTF render is the neutral grey; the model stands out from it.
TEST(GltfLook, NeutralGreyBackground) {
    const fs::path file = fs::path(GBR_GLTF_SAMPLES) / "Box" / "Box.glb";
    if (!fs::exists(file)) GTEST_SKIP() << "glTF sample models not found at " GBR_GLTF_SAMPLES;
    const FrameResult frame = renderOrFail(loadForRender(file, ""));
    const float* corner = frame.radiance.at(0, 0);
    EXPECT_EQ(corner[3], 0.0f);
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(corner[c], float(kGltfBackground));
}

}  // namespace
}  // namespace gbr::test
