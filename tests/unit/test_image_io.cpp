// Image files (SPEC 1, 6, 7): PNG and EXR round trips, orientation, half saturation, atomic
// writes, readers' errors, and the progress reporter that long writes sit behind.
#include "image/image.h"
#include "util/atomic_file.h"
#include "util/progress.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <chrono>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace gbr {
namespace {

namespace fs = std::filesystem;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

class ImageIo : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("gbr_image_io_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path file(const std::string& name) const { return dir_ / name; }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
        return names;
    }
    fs::path dir_;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void spit(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

// A 4x3 image whose top-left pixel is pure red and whose other pixels are distinct greys, so
// a flipped or mirrored file is caught.
ImageRGBA testImage() {
    ImageRGBA image{4, 3, std::vector<float>(4 * 3 * 4)};
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            float v = float(y * 4 + x) / 16.0f;
            float* p = image.at(x, y);
            p[0] = p[1] = p[2] = v;
            p[3] = 0.5f + 0.04f * float(x);
        }
    float* tl = image.at(0, 0);
    tl[0] = 1.0f, tl[1] = 0.0f, tl[2] = 0.0f, tl[3] = 1.0f;
    return image;
}

// --- A minimal PNG writer (stored deflate blocks), to make files stb cannot write: 16-bit,
// grey, and headers with absurd sizes.
std::uint32_t crc32(const std::string& data) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char byte : data) {
        c ^= byte;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}
std::string be32(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}
std::string chunk(const std::string& type, const std::string& data) {
    return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}
std::string makePng(std::uint32_t width, std::uint32_t height, int bit_depth, int color_type,
                    const std::string& scanlines /* each row starts with filter byte 0 */) {
    std::string ihdr = be32(width) + be32(height) + char(bit_depth) + char(color_type) +
                       std::string(3, '\0');
    std::string z = "\x78\x01";
    std::uint32_t a = 1, b = 0;
    for (unsigned char byte : scanlines) a = (a + byte) % 65521, b = (b + a) % 65521;
    for (std::size_t pos = 0; pos == 0 || pos < scanlines.size(); pos += 65535) {
        std::size_t n = std::min<std::size_t>(65535, scanlines.size() - pos);
        bool last = pos + n >= scanlines.size();
        z += char(last ? 1 : 0);
        z += char(n & 0xff), z += char(n >> 8), z += char(~n & 0xff), z += char((~n >> 8) & 0xff);
        z += scanlines.substr(pos, n);
    }
    z += be32((b << 16) | a);
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) +
           chunk("IEND", "");
}

// --- PNG

TEST_F(ImageIo, PngRoundTripKeepsValuesAndOrientation) {
    ImageRGBA image = testImage();
    ASSERT_TRUE(writePng(file("a.png"), image, {}));
    auto read = readImage(file("a.png"));
    ASSERT_TRUE(read) << read.error().message;
    ASSERT_EQ(read->width, 4);
    ASSERT_EQ(read->height, 3);
    const float* tl = read->at(0, 0);
    EXPECT_FLOAT_EQ(tl[0], 1.0f);
    EXPECT_FLOAT_EQ(tl[1], 0.0f);
    EXPECT_FLOAT_EQ(tl[2], 0.0f);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < 3; ++c) {
                // The 8-bit code survives the trip exactly: decode then encode is the identity
                // on codes.
                EXPECT_EQ(encodeDisplay8(read->at(x, y)[c], {}),
                          encodeDisplay8(image.at(x, y)[c], {}))
                    << x << "," << y;
                EXPECT_NEAR(read->at(x, y)[c], image.at(x, y)[c], 0.02) << x << "," << y;
            }
    EXPECT_FLOAT_EQ(read->at(3, 2)[3], 1.0f);  // RGB PNG: alpha reads as 1
}

TEST_F(ImageIo, PngUsesTheTonemap) {
    ImageRGBA image{1, 1, {3.0f, 1.0f, 0.5f, 1.0f}};
    ASSERT_TRUE(writePng(file("r.png"), image, {Tonemap::Reinhard, 1.0}));
    auto read = readImage(file("r.png"));
    ASSERT_TRUE(read);
    // Reinhard of 3 is 0.75; of 1 is 0.5; of 0.5 is 1/3 (then sRGB, 8 bits, decoded back).
    EXPECT_NEAR(read->pixels[0], 0.75, 0.01);
    EXPECT_NEAR(read->pixels[1], 0.5, 0.01);
    EXPECT_NEAR(read->pixels[2], 1.0 / 3.0, 0.01);
}

TEST_F(ImageIo, Reads16BitAndGreyPngs) {
    // 2x1, 16-bit RGB: left 0xFFFF,0,0x8000; right 0x0101 (= 257/65535) grey.
    std::string rows("\0\xff\xff\x00\x00\x80\x00\x01\x01\x01\x01\x01\x01", 13);
    spit(file("16.png"), makePng(2, 1, 16, 2, rows));
    auto read = readImage(file("16.png"));
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_FLOAT_EQ(read->pixels[0], 1.0f);
    EXPECT_FLOAT_EQ(read->pixels[1], 0.0f);
    EXPECT_NEAR(read->pixels[2], srgbDecode(32768.0 / 65535.0), 1e-6);
    EXPECT_NEAR(read->pixels[4], srgbDecode(257.0 / 65535.0), 1e-7);
    EXPECT_FLOAT_EQ(read->pixels[7], 1.0f);

    // 1x2 8-bit grey + alpha: top (128, 255), bottom (0, 64).
    std::string grey = std::string("\0\x80\xff\0\0\x40", 6);
    spit(file("ga.png"), makePng(1, 2, 8, 4, grey));
    auto ga = readImage(file("ga.png"));
    ASSERT_TRUE(ga) << ga.error().message;
    EXPECT_NEAR(ga->pixels[0], srgbDecode(128.0 / 255.0), 1e-6);
    EXPECT_FLOAT_EQ(ga->pixels[0], ga->pixels[2]);
    EXPECT_FLOAT_EQ(ga->pixels[3], 1.0f);
    EXPECT_FLOAT_EQ(ga->pixels[4], 0.0f);
    EXPECT_NEAR(ga->pixels[7], 64.0 / 255.0, 1e-7);  // alpha is linear, not sRGB
}

// --- EXR

TEST_F(ImageIo, ExrFloatRoundTripIsExact) {
    ImageRGBA image = testImage();
    image.at(1, 2)[0] = 12345.678f;
    image.at(2, 2)[1] = -0.001f;
    auto report = writeExr(file("f.exr"), image, false);
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_TRUE(report->clean());
    auto read = readImage(file("f.exr"));
    ASSERT_TRUE(read) << read.error().message;
    ASSERT_EQ(read->width, 4);
    ASSERT_EQ(read->height, 3);
    EXPECT_EQ(read->pixels, image.pixels);  // bit-exact, top-left red included

    Imf::InputFile exr(file("f.exr").c_str());
    EXPECT_EQ(exr.header().compression(), Imf::ZIP_COMPRESSION);
    EXPECT_EQ(exr.header().channels().findChannel("R")->type, Imf::FLOAT);
    EXPECT_NE(exr.header().channels().findChannel("A"), nullptr);
}

TEST_F(ImageIo, ExrHalfRoundTripAndSaturation) {
    ImageRGBA image = testImage();  // multiples of 1/16 and 0.04 steps: close in half
    image.at(3, 0)[0] = 1.0e6f;
    image.at(3, 0)[1] = -70000.0f;
    image.at(3, 0)[2] = kInf;
    image.at(3, 1)[0] = kNaN;
    auto report = writeExr(file("h.exr"), image, true);
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_EQ(report->saturated_values, 3u);
    EXPECT_EQ(report->nan_values, 1u);
    auto read = readImage(file("h.exr"));
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_FLOAT_EQ(read->at(0, 0)[0], 1.0f);
    EXPECT_FLOAT_EQ(read->at(0, 0)[1], 0.0f);
    EXPECT_FLOAT_EQ(read->at(3, 0)[0], 65504.0f);
    EXPECT_FLOAT_EQ(read->at(3, 0)[1], -65504.0f);
    EXPECT_FLOAT_EQ(read->at(3, 0)[2], 65504.0f);
    EXPECT_FLOAT_EQ(read->at(3, 1)[0], 0.0f);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x)
            for (int c = 0; c < 4; ++c)  // half keeps 11 significant bits
                EXPECT_NEAR(read->at(x, y)[c], image.at(x, y)[c],
                            std::abs(image.at(x, y)[c]) * 1e-3);
    Imf::InputFile exr(file("h.exr").c_str());
    EXPECT_EQ(exr.header().channels().findChannel("G")->type, Imf::HALF);
}

TEST_F(ImageIo, ExrFloatSaturatesNonFiniteBeauty) {
    ImageRGBA image{2, 1, {kInf, -kInf, kNaN, 1.0f, 0.5f, 0.5f, 0.5f, 1.0f}};
    auto report = writeExr(file("nf.exr"), image, false);
    ASSERT_TRUE(report);
    EXPECT_EQ(report->saturated_values, 2u);
    EXPECT_EQ(report->nan_values, 1u);
    auto read = readImage(file("nf.exr"));
    ASSERT_TRUE(read);
    EXPECT_EQ(read->pixels[0], std::numeric_limits<float>::max());
    EXPECT_EQ(read->pixels[1], -std::numeric_limits<float>::max());
    EXPECT_EQ(read->pixels[2], 0.0f);
}

ChannelImage dumpLike() {
    ChannelImage image;
    image.width = 2;
    image.height = 2;
    image.channels = {
        {"R", {1.0f, 0.25f, 0.5f, 0.125f}},  {"G", {0.0f, 0.25f, 0.5f, 0.125f}},
        {"B", {0.0f, 0.25f, 0.5f, 0.125f}},  {"A", {1.0f, 1.0f, 1.0f, 0.0f}},
        {"albedo.R", {0.1f, 0.2f, 0.3f, 0.4f}}, {"Z", {1234.567f, 2.5f, 3.25f, kInf}},
        {"P.X", {10000.123f, 0.0f, 0.0f, 0.0f}}, {"object.X", {0.0f, 1.0f, 4097.0f, -1.0f}},
        {"primitive.X", {0.0f, 70001.0f, 2.0f, -1.0f}},
    };
    image.string_attributes = {{"gbr:scene", "scenes/showcase.json"}, {"gbr:version", "0.1.0"}};
    std::vector<float> view(16);
    for (int i = 0; i < 16; ++i) view[i] = float(i) + 0.5f;
    image.matrix_attributes = {{"worldToCamera", view}};
    return image;
}

TEST_F(ImageIo, ExrChannelsRoundTripWithAttributes) {
    ChannelImage image = dumpLike();
    auto report = writeExrChannels(file("dump.exr"), image, false);
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_TRUE(report->clean());  // the +Inf depth background is written verbatim
    auto read = readExrChannels(file("dump.exr"));
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_EQ(read->width, 2);
    EXPECT_EQ(read->height, 2);
    ASSERT_EQ(read->channels.size(), image.channels.size());
    for (const ImageChannel& channel : image.channels) {
        const ImageChannel* got = read->find(channel.name);
        ASSERT_NE(got, nullptr) << channel.name;
        EXPECT_EQ(got->values, channel.values) << channel.name;
    }
    EXPECT_EQ(read->string_attributes.at("gbr:scene"), "scenes/showcase.json");
    EXPECT_EQ(read->string_attributes.at("gbr:version"), "0.1.0");
    EXPECT_EQ(read->matrix_attributes.at("worldToCamera"), image.matrix_attributes.at("worldToCamera"));
}

TEST_F(ImageIo, ExrChannelsHalfKeepsIdsDepthAndPositionsFloat) {
    ChannelImage image = dumpLike();
    auto report = writeExrChannels(file("dump.exr"), image, true);
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_TRUE(report->clean());
    Imf::InputFile exr(file("dump.exr").c_str());
    const Imf::ChannelList& list = exr.header().channels();
    EXPECT_EQ(list.findChannel("albedo.R")->type, Imf::HALF);
    EXPECT_EQ(list.findChannel("R")->type, Imf::HALF);
    for (const char* name : {"Z", "P.X", "object.X", "primitive.X"})
        EXPECT_EQ(list.findChannel(name)->type, Imf::FLOAT) << name;
    auto read = readExrChannels(file("dump.exr"));
    ASSERT_TRUE(read) << read.error().message;
    for (const char* name : {"Z", "P.X", "object.X", "primitive.X"})
        EXPECT_EQ(read->find(name)->values, image.find(name)->values) << name;
    EXPECT_NEAR(read->find("albedo.R")->values[0], 0.1f, 1e-4);
}

TEST_F(ImageIo, ExrWithoutAlphaReadsOpaque) {
    ChannelImage image;
    image.width = 1;
    image.height = 1;
    image.channels = {{"R", {0.5f}}, {"G", {0.25f}}, {"B", {2.0f}}};
    ASSERT_TRUE(writeExrChannels(file("rgb.exr"), image, false));
    auto read = readImage(file("rgb.exr"));
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_EQ(read->pixels, (std::vector<float>{0.5f, 0.25f, 2.0f, 1.0f}));
}

TEST_F(ImageIo, WritersRefuseBadImages) {
    ImageRGBA empty;
    auto png = writePng(file("e.png"), empty, {});
    ASSERT_FALSE(png);
    EXPECT_EQ(png.error().code, ExitCode::BadInput);
    EXPECT_NE(png.error().message.find("e.png"), std::string::npos);
    ImageRGBA short_buffer{2, 2, std::vector<float>(3)};
    EXPECT_FALSE(writeExr(file("s.exr"), short_buffer, false));
    ChannelImage twice;
    twice.width = twice.height = 1;
    twice.channels = {{"R", {1.0f}}, {"R", {2.0f}}};
    EXPECT_FALSE(writeExrChannels(file("t.exr"), twice, false));
    EXPECT_TRUE(entries().empty());
}

// --- Atomic writes

TEST_F(ImageIo, AtomicWriteFailureLeavesExistingFileAndNoTemporary) {
    const fs::path out = file("out.exr");
    spit(out, "the old content");
    auto failed = writeFileAtomically(out, [](const fs::path& temp) -> Result<void> {
        spit(temp, "half of a new file");
        return runtimeError("out.exr: simulated failure");
    });
    ASSERT_FALSE(failed);
    EXPECT_EQ(failed.error().message, "out.exr: simulated failure");
    EXPECT_EQ(slurp(out), "the old content");
    EXPECT_EQ(entries(), std::vector<std::string>{"out.exr"});

    auto threw = writeFileAtomically(out, [](const fs::path& temp) -> Result<void> {
        spit(temp, "partial");
        throw std::runtime_error("boom");
    });
    ASSERT_FALSE(threw);
    EXPECT_NE(threw.error().message.find(out.string()), std::string::npos);
    EXPECT_NE(threw.error().message.find("boom"), std::string::npos);
    EXPECT_EQ(slurp(out), "the old content");
    EXPECT_EQ(entries(), std::vector<std::string>{"out.exr"});
}

TEST_F(ImageIo, AtomicWriteReplacesOnSuccess) {
    const fs::path out = file("out.bin");
    spit(out, "old");
    ASSERT_TRUE(writeFileAtomically(out, std::string_view("new bytes")));
    EXPECT_EQ(slurp(out), "new bytes");
    EXPECT_EQ(entries(), std::vector<std::string>{"out.bin"});
}

TEST_F(ImageIo, AtomicWriteNamesFileAndReasonWhenFolderIsMissing) {
    const fs::path out = file("missing/folder/x.png");
    auto written = writePng(out, testImage(), {});
    ASSERT_FALSE(written);
    EXPECT_EQ(written.error().code, ExitCode::Runtime);
    EXPECT_NE(written.error().message.find(out.string()), std::string::npos);
    EXPECT_NE(written.error().message.find("No such file or directory"), std::string::npos);
}

TEST_F(ImageIo, FailedPngAndExrWritesKeepTheOldOutput) {
    // A folder where the output should go: the rename fails, the folder survives, no temporary.
    fs::create_directories(file("taken.exr"));
    auto exr = writeExr(file("taken.exr"), testImage(), false);
    ASSERT_FALSE(exr);
    EXPECT_NE(exr.error().message.find("taken.exr"), std::string::npos);
    EXPECT_TRUE(fs::is_directory(file("taken.exr")));
    EXPECT_EQ(entries(), std::vector<std::string>{"taken.exr"});
}

// --- Reader errors

void expectReadError(const fs::path& path, const std::string& reason_part = "") {
    auto read = readImage(path);
    ASSERT_FALSE(read) << path;
    EXPECT_EQ(read.error().code, ExitCode::BadInput);
    EXPECT_NE(read.error().message.find(path.string()), std::string::npos) << read.error().message;
    if (!reason_part.empty()) {
        EXPECT_NE(read.error().message.find(reason_part), std::string::npos)
            << read.error().message;
    }
}

TEST_F(ImageIo, ReadErrorsNameTheFile) {
    expectReadError(file("nope.png"), "No such file");
    spit(file("garbage.png"), "this is not an image at all");
    expectReadError(file("garbage.png"), "not a PNG or OpenEXR");
    spit(file("empty.exr"), "");
    expectReadError(file("empty.exr"));
    expectReadError(dir_, "folder");
    auto channels = readExrChannels(file("garbage.png"));
    ASSERT_FALSE(channels);
    EXPECT_NE(channels.error().message.find("garbage.png"), std::string::npos);
}

TEST_F(ImageIo, TruncatedFilesAreErrors) {
    ImageRGBA big{64, 64, std::vector<float>(64 * 64 * 4)};
    for (std::size_t i = 0; i < big.pixels.size(); ++i) big.pixels[i] = float(i % 97) / 97.0f;
    ASSERT_TRUE(writePng(file("full.png"), big, {}));
    ASSERT_TRUE(writeExr(file("full.exr"), big, false));
    for (const char* name : {"full.png", "full.exr"}) {
        std::string bytes = slurp(file(name));
        const std::string cut = std::string("cut_") + name;
        spit(file(cut), bytes.substr(0, bytes.size() / 2));
        expectReadError(file(cut));
        // Garbage after a valid header.
        std::string corrupt = bytes;
        for (std::size_t i = 100; i < corrupt.size(); ++i) corrupt[i] = char(i * 31);
        const std::string bad = std::string("bad_") + name;
        spit(file(bad), corrupt);
        expectReadError(file(bad));
    }
}

TEST_F(ImageIo, OversizedPngIsRefusedBeforeDecoding) {
    // A valid-looking header claiming 20000 x 1, with one row of data.
    std::string row = std::string("\0", 1) + std::string(20000 * 3, '\x10');
    spit(file("wide.png"), makePng(20000, 1, 8, 2, row));
    expectReadError(file("wide.png"), "20000x1");
}

// --- Progress

std::string readBack(std::FILE* f) {
    std::fflush(f);
    std::rewind(f);
    std::string s;
    for (int c; (c = std::fgetc(f)) != EOF;) s += char(c);
    return s;
}

// A clock the test moves by hand, so that the elapsed time and the estimate are exact.
struct FakeClock {
    double now = 0.0;
    ProgressReporter::Options options(double delay_s = 0.0) {
        return {.delay_s = delay_s, .tick_s = 0.0, .clock = [this] { return now; }};
    }
};

TEST(Progress, PrintsPercentageBarAndEstimateAndEndsTheLine) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    FakeClock clock;
    {
        ProgressReporter progress("reference", 1000, f, true, clock.options());
        clock.now = 0.004;
        progress.advance(1);    // 0%: 999 more units at 4 ms each
        progress.advance(1);    // still 0%: nothing new
        clock.now = 1.0;
        progress.advance(498);  // 50% after 1 s: as much again to go
        clock.now = 2.0;
        progress.advance(500);  // 100%
    }
    EXPECT_EQ(readBack(f),
              "\rreference: 0% [                    ] 0.0 s, about 4.0 s left\x1b[K"
              "\rreference: 50% [##########          ] 1.0 s, about 1.0 s left\x1b[K"
              "\rreference: 100% [####################] 2.0 s\x1b[K"
              "\rreference: 100% [####################] 2.0 s\x1b[K\n");
    std::fclose(f);
}

TEST(Progress, WorkShorterThanTheDelayPrintsNothing) {
    std::FILE* f = std::tmpfile();
    FakeClock clock;
    {
        ProgressReporter progress("render", 10, f, true, clock.options(1.0));
        clock.now = 0.9;
        progress.advance(5);
        progress.step(8, 10, "readback pass");
        clock.now = 0.95;
        progress.advance(2);
    }
    EXPECT_EQ(readBack(f), "");
    std::fclose(f);
}

TEST(Progress, StepsNameTheStageAndTheTotalMayGrow) {
    std::FILE* f = std::tmpfile();
    FakeClock clock;
    {
        ProgressReporter progress("render", 0, f, true, clock.options(1.0));
        clock.now = 0.5;
        progress.step(0, 7, "loading the scene");  // before the delay: not shown
        clock.now = 2.0;
        progress.step(1, 7, "uploading the scene");
        clock.now = 4.0;
        progress.step(2, 5, "lighting pass");  // the frame turned out to have fewer passes
        progress.step(5, 5, "");
    }
    EXPECT_EQ(readBack(f),
              "\rrender: 14% [##                  ] uploading the scene, 2.0 s, about 12 s left\x1b[K"
              "\rrender: 40% [########            ] lighting pass, 4.0 s, about 6.0 s left\x1b[K"
              "\rrender: 100% [####################] 4.0 s\x1b[K"
              "\rrender: 100% [####################] 4.0 s\x1b[K\n");
    std::fclose(f);
}

TEST(Progress, StoppedWorkEndsAtItsShare) {
    std::FILE* f = std::tmpfile();
    FakeClock clock;
    {
        ProgressReporter progress("bench", 4, f, true, clock.options());
        clock.now = 3.0;
        progress.advance();
    }
    EXPECT_EQ(readBack(f), "\rbench: 25% [#####               ] 3.0 s, about 9.0 s left\x1b[K"
                           "\rbench: 25% [#####               ] 3.0 s\x1b[K\n");
    std::fclose(f);
}

TEST(Progress, DurationsReadAsAUserWouldSayThem) {
    EXPECT_EQ(ProgressReporter::formatLine("x", 1, 2, "", 0.42, 0.42, false),
              "x: 50% [##########          ] 0.4 s, about 0.4 s left");
    EXPECT_EQ(ProgressReporter::formatLine("x", 1, 2, "", 42.4, 42.4, false),
              "x: 50% [##########          ] 42 s, about 42 s left");
    EXPECT_EQ(ProgressReporter::formatLine("x", 1, 3, "", 92.4, 92.4, false),
              "x: 33% [######              ] 92 s, about 3 min 05 s left");
    EXPECT_EQ(ProgressReporter::formatLine("x", 0, 3, "geometry pass", 0.0, 1.3, false),
              "x: 0% [                    ] geometry pass, 1.3 s");
}

// During one long step the estimate made when the step began counts down, and is dropped
// once the step outlasts it.
TEST(Progress, EstimateCountsDownAndIsDroppedWhenOverrun) {
    EXPECT_EQ(ProgressReporter::formatLine("x", 1, 2, "lighting pass", 2.0, 3.5, false),
              "x: 50% [##########          ] lighting pass, 3.5 s, about 0.5 s left");
    EXPECT_EQ(ProgressReporter::formatLine("x", 1, 2, "lighting pass", 2.0, 4.5, false),
              "x: 50% [##########          ] lighting pass, 4.5 s");
}

TEST(Progress, DisabledPrintsNothing) {
    std::FILE* f = std::tmpfile();
    {
        ProgressReporter progress("quiet", 10, f, false);
        EXPECT_FALSE(progress.enabled());
        progress.advance(10);
        progress.step(1, 2, "x");
        progress.finish();
    }
    EXPECT_EQ(readBack(f), "");
    std::fclose(f);
    // --quiet wins even on a terminal.
    EXPECT_FALSE(ProgressReporter("x", 1, /*quiet=*/true).enabled());
}

// A ticker redraws the line during one long step, so the time moves on screen.
TEST(Progress, TickerRedrawsDuringALongStep) {
    std::FILE* f = std::tmpfile();
    {
        ProgressReporter progress("render", 4, f, true, {.delay_s = 0.0, .tick_s = 0.01, .clock = {}});
        progress.step(1, 4, "lighting pass");
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    const std::string out = readBack(f);
    std::size_t lines = 0;
    for (std::size_t pos = 0; (pos = out.find("lighting pass", pos)) != std::string::npos; ++pos) ++lines;
    EXPECT_GE(lines, 3u) << out;  // one from step(), the rest from the ticker (about 20)
    EXPECT_EQ(out.back(), '\n');
    std::fclose(f);
}

TEST(Progress, ThreadsAdvanceTogether) {
    std::FILE* f = std::tmpfile();
    {
        ProgressReporter progress("tiles", 4000, f, true);
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t)
            threads.emplace_back([&] {
                for (int i = 0; i < 1000; ++i) progress.advance();
            });
        for (auto& t : threads) t.join();
    }
    std::string out = readBack(f);
    EXPECT_NE(out.find("tiles: 100% [####################] "), std::string::npos);
    EXPECT_EQ(out.back(), '\n');
    // Percentages never go backwards on screen.
    int previous = -1;
    for (std::size_t pos = 0; (pos = out.find("tiles: ", pos)) != std::string::npos;) {
        pos += 7;
        int v = std::stoi(out.substr(pos));
        EXPECT_GE(v, previous);
        previous = v;
    }
    std::fclose(f);
}

}  // namespace
}  // namespace gbr
