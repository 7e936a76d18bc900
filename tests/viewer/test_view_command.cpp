// gbr view as a user runs it, under a virtual display (CTest starts this executable through
// run_under_xvfb.sh): its scripted screenshots against `gbr render` and `gbr dump` of the same
// scene and size, after a resize between frames, and without a display.
//
// Tolerances, and why (at most 0.1% of pixels off by more than 2/255):
// - The window's context (GLX or EGL under Xvfb) and the headless one of render and dump
//   (EGL, OSMesa) reach the same driver here, so the radiance is the same; what differs is
//   the encoding: float on the GPU, double on the CPU, which round 255 v differently only
//   where it lies within float rounding of a half-integer (1 code value; see
//   tests/gl/test_display_passes.cpp, which measures it). 2/255 leaves room for a GPU
//   driver whose window and headless contexts differ in the last bits of pow or division;
//   0.1% of pixels for triangle edges where such a difference moves coverage by a sample.
#include "support/display_mapping_reference.h"

#include "frame/display_view.h"
#include "image/image.h"
#include "scene/scene_loader.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gbr::test {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 160;
constexpr int kHeight = 90;
constexpr int kTolerance = 2;          // code values (2/255)
constexpr double kShareAllowed = 1e-3;  // of the pixels

class ViewCommand : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("gbr-view-test-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Runs `gbr ARGS` in the test's folder (120 s at most, so a hang cannot outlive the
    // test); returns the exit status and keeps stderr.
    int gbr(const std::string& args, const std::string& env = "") {
        const std::string command = "cd '" + dir_.string() + "' && " + env + " timeout 120 '" GBR_BINARY "' " + args +
                                    " >out.txt 2>err.txt";
        const int status = std::system(command.c_str());
        std::ifstream in(dir_ / "err.txt");
        std::stringstream text;
        text << in.rdbuf();
        stderr_ = text.str();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    fs::path dir_;
    std::string stderr_;
};

std::string sizeOption(int w, int h) { return "--size " + std::to_string(w) + "x" + std::to_string(h); }

// The 8-bit code values of a PNG (readImage decodes sRGB to linear; encoding back recovers
// each code exactly: the decoded float is within 1e-7 of the code's linear value).
std::vector<Rgb8> readCodes(const std::string& file, int& w, int& h) {
    auto image = readImage(file);
    EXPECT_TRUE(image) << (image ? "" : image.error().message);
    if (!image) return {};
    w = image->width;
    h = image->height;
    std::vector<Rgb8> codes(std::size_t(w) * h);
    for (std::size_t i = 0; i < codes.size(); ++i)
        for (int c = 0; c < 3; ++c) codes[i][std::size_t(c)] = int(quantize8(srgbEncode(image->pixels[4 * i + c])));
    return codes;
}

void expectSameImage(const std::string& a, const std::string& b, int w, int h) {
    int wa = 0, ha = 0, wb = 0, hb = 0;
    const auto x = readCodes(a, wa, ha), y = readCodes(b, wb, hb);
    ASSERT_EQ(wa, w);
    ASSERT_EQ(ha, h);
    ASSERT_EQ(wb, w);
    ASSERT_EQ(hb, h);
    DisplayDifference d;
    for (std::size_t i = 0; i < x.size(); ++i) addPixel(d, int(i % w), int(i / w), x[i], y[i], kTolerance);
    std::printf("%s vs %s: largest difference %d/255, %zu pixels over %d/255\n", fs::path(a).filename().c_str(),
                fs::path(b).filename().c_str(), d.largest, d.pixels_over, kTolerance);
    EXPECT_LE(double(d.pixels_over), kShareAllowed * double(w) * h) << d.first;
}

TEST_F(ViewCommand, ScreenshotAfterThreeFramesIsGbrRendersImage) {
    ASSERT_EQ(gbr("view --quiet " + sizeOption(kWidth, kHeight) + " --frames 3 --screenshot shot.png"), 0) << stderr_;
    ASSERT_EQ(gbr("render --quiet " + sizeOption(kWidth, kHeight) + " -o render.png"), 0) << stderr_;
    expectSameImage(path("shot.png"), path("render.png"), kWidth, kHeight);
    // A scene with transparency and an outline: every pass before the tonemap.
    const std::string toon = std::string("'") + GBR_SOURCE_DIR "/scenes/toon-glass.json'";
    ASSERT_EQ(gbr("view --quiet " + toon + " " + sizeOption(kWidth, kHeight) + " --frames 2 --screenshot toon.png"), 0)
        << stderr_;
    ASSERT_EQ(gbr("render --quiet " + toon + " " + sizeOption(kWidth, kHeight) + " -o toon-render.png"), 0) << stderr_;
    expectSameImage(path("toon.png"), path("toon-render.png"), kWidth, kHeight);
}

TEST_F(ViewCommand, VerboseReportsTheMedianFrameTime) {
    ASSERT_EQ(gbr("view --verbose " + sizeOption(kWidth, kHeight) + " --frames 4"), 0) << stderr_;
    EXPECT_NE(stderr_.find("4 frames at 160x90: median frame "), std::string::npos) << stderr_;
}

// The dump's channels at pixel i.
DumpPixel dumpPixel(const ChannelImage& dump, std::size_t i) {
    auto at = [&](const char* name) {
        const ImageChannel* c = dump.find(name);
        EXPECT_NE(c, nullptr) << name;
        return c ? double(c->values[i]) : 0.0;
    };
    auto rgb = [&](const std::string& layer, const char* a, const char* b, const char* c) {
        return glm::dvec3(at((layer + a).c_str()), at((layer + b).c_str()), at((layer + c).c_str()));
    };
    DumpPixel p;
    p.albedo = rgb("albedo.", "R", "G", "B");
    p.normal = rgb("N.", "X", "Y", "Z");
    p.position = rgb("P.", "X", "Y", "Z");
    p.z = at("Z");
    p.material = at("material.X");
    p.ambient = rgb("ambient.", "R", "G", "B");
    p.diffuse = rgb("diffuse.", "R", "G", "B");
    p.specular = rgb("specular.", "R", "G", "B");
    p.lights = at("lights.X");
    // Written only when a light casts (SPEC 7); the view shows 0 otherwise.
    const ImageChannel* shadowed = dump.find("shadowed.X");
    p.shadowed = shadowed ? double(shadowed->values[i]) : 0.0;
    return p;
}

// The screenshot of `view` against the dump after docs/viewer.md's mapping.
void expectViewMatchesDump(const std::string& screenshot, const ChannelImage& dump, DisplayView view,
                           const ViewScales& scales) {
    int w = 0, h = 0;
    const auto got = readCodes(screenshot, w, h);
    ASSERT_EQ(w, dump.width);
    ASSERT_EQ(h, dump.height);
    DisplayDifference d;
    std::size_t label_pixels = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            const LegendPart legend = view == DisplayView::LightCount || view == DisplayView::Shadowed
                                          ? legendPartOf(x, y, w, h)
                                          : LegendPart::None;
            if (legend == LegendPart::Labels) {  // black, or white where a digit is
                label_pixels += got[i] == Rgb8{255, 255, 255};
                addPixel(d, x, y, got[i], got[i] == Rgb8{255, 255, 255} ? got[i] : Rgb8{0, 0, 0}, kTolerance);
                continue;
            }
            const Rgb8 want =
                legend == LegendPart::Bar ? legendBarColor(x, w) : expectedDisplay(view, dumpPixel(dump, i), scales);
            addPixel(d, x, y, got[i], want, kTolerance);
        }
    std::printf("view %s: largest difference %d/255, %zu pixels over %d/255\n", displayViewName(view), d.largest,
                d.pixels_over, kTolerance);
    EXPECT_LE(double(d.pixels_over), kShareAllowed * double(w) * h) << displayViewName(view) << ": " << d.first;
    if (view == DisplayView::LightCount || view == DisplayView::Shadowed) {
        EXPECT_GT(label_pixels, 20u) << "the legend's labels are drawn";
    }
}

Scene showcaseAt(int w, int h) {
    Scene scene = builtinShowcaseScene();
    scene.image.width = w;
    scene.image.height = h;
    return scene;
}

TEST_F(ViewCommand, EveryDebugViewIsItsDumpChannelAfterTheDocumentedMapping) {
    ASSERT_EQ(gbr("dump --quiet " + sizeOption(kWidth, kHeight) + " -o dump.exr"), 0) << stderr_;
    auto dump = readExrChannels(path("dump.exr"));
    ASSERT_TRUE(dump) << dump.error().message;
    const Scene scene = showcaseAt(kWidth, kHeight);
    const ViewScales scales = viewScalesOf(scene, scene.camera, scene.lights.size());
    for (int v = 1; v < kDisplayViewCount; ++v) {
        const std::string name = displayViewName(DisplayView(v));
        ASSERT_EQ(gbr("view --quiet " + sizeOption(kWidth, kHeight) + " --frames 2 --view " + name + " --screenshot " +
                      name + ".png"),
                  0)
            << stderr_;
        expectViewMatchesDump(path(name + ".png"), *dump, DisplayView(v), scales);
    }
}

TEST_F(ViewCommand, AForwardDebugViewShowsTheFinalImage) {
    ASSERT_EQ(gbr("view --quiet --lighting forward " + sizeOption(kWidth, kHeight) +
                  " --frames 2 --view normals --screenshot shot.png"),
              0)
        << stderr_;
    ASSERT_EQ(gbr("render --quiet --lighting forward " + sizeOption(kWidth, kHeight) + " -o render.png"), 0) << stderr_;
    expectSameImage(path("shot.png"), path("render.png"), kWidth, kHeight);
}

TEST_F(ViewCommand, AResizeBetweenFramesLeavesNoStaleTarget) {
    // Larger, then smaller than the first size: every pooled target is reallocated twice.
    ASSERT_EQ(gbr("view --quiet " + sizeOption(kWidth, kHeight) +
                  " --frames 4 --resize-at 2:240x150 --resize-at 4:120x72 --screenshot shot.png"),
              0)
        << stderr_;
    ASSERT_EQ(gbr("render --quiet " + sizeOption(120, 72) + " -o render.png"), 0) << stderr_;
    expectSameImage(path("shot.png"), path("render.png"), 120, 72);
    // A debug view after a resize: the decode pass's targets follow too.
    ASSERT_EQ(gbr("view --quiet " + sizeOption(kWidth, kHeight) +
                  " --frames 3 --view positions --resize-at 3:200x112 --screenshot positions.png"),
              0)
        << stderr_;
    ASSERT_EQ(gbr("dump --quiet " + sizeOption(200, 112) + " -o dump.exr"), 0) << stderr_;
    auto dump = readExrChannels(path("dump.exr"));
    ASSERT_TRUE(dump) << dump.error().message;
    const Scene scene = showcaseAt(200, 112);
    expectViewMatchesDump(path("positions.png"), *dump, DisplayView::Positions,
                          viewScalesOf(scene, scene.camera, scene.lights.size()));
}

TEST_F(ViewCommand, WithoutADisplayItSaysSoAndExits3) {
    EXPECT_EQ(gbr("view --frames 1", "env -u DISPLAY -u WAYLAND_DISPLAY"), 3);
    EXPECT_NE(stderr_.find("no display"), std::string::npos) << stderr_;
    EXPECT_NE(stderr_.find("xvfb-run"), std::string::npos) << stderr_;
    EXPECT_EQ(gbr("view --frames 1", "env DISPLAY=:31999"), 3) << "a display nobody serves";
    EXPECT_NE(stderr_.find("no display"), std::string::npos) << stderr_;
}

TEST_F(ViewCommand, BadOptionsFailBeforeAnyWindow) {
    EXPECT_EQ(gbr("view --screenshot shot.png"), 2) << "--screenshot needs --frames";
    EXPECT_EQ(gbr("view --frames 1 --view heatmap"), 2);
    EXPECT_EQ(gbr("view --frames 1 --resize-at 0:10x10"), 2);
    EXPECT_NE(stderr_.find("--resize-at"), std::string::npos) << stderr_;
    EXPECT_EQ(gbr("view --frames 1 --screenshot shot.exr"), 2);
    // A folder that does not exist is an I/O failure, exit 1, as for every output (docs/cli.md).
    EXPECT_EQ(gbr("view --frames 1 --screenshot no-such-folder/shot.png"), 1) << stderr_;
    EXPECT_NE(stderr_.find("does not exist"), std::string::npos) << stderr_;
    EXPECT_FALSE(fs::exists(dir_ / "shot.png"));
}

}  // namespace
}  // namespace gbr::test
