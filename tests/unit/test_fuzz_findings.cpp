// The in-memory entry points (glTF with an in-memory file set, images from bytes) give what
// the path-based ones give, and the bugs the fuzzers found stay fixed with the messages the
// fixes promise (tests/data/fuzz-regressions, docs/hardening.md).
#include "image/image.h"
#include "scene/gltf_file_set.h"
#include "scene/scene_loader.h"
#include "scene/texture_io.h"
#include "test_gltf_util.h"

#include <gtest/gtest.h>

namespace gbr::test {
namespace {

const fs::path kRegressions = fs::path(GBR_SOURCE_DIR) / "tests/data/fuzz-regressions";

// Every file of a sample's folder, by name: what a .gltf there may name.
gltf::MemoryFileSet folderInMemory(const fs::path& folder) {
    gltf::MemoryFileSet files;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.is_regular_file())
            files.add(entry.path().filename().string(), readFile(entry.path()));
    return files;
}

void expectSameScene(const Scene& a, const Scene& b) {
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        ASSERT_EQ(a.meshes[m].vertices.size(), b.meshes[m].vertices.size());
        EXPECT_EQ(a.meshes[m].indices, b.meshes[m].indices);
        for (std::size_t v = 0; v < a.meshes[m].vertices.size(); ++v)
            EXPECT_EQ(a.meshes[m].vertices[v].position, b.meshes[m].vertices[v].position);
    }
    ASSERT_EQ(a.textures.size(), b.textures.size());
    for (std::size_t t = 0; t < a.textures.size(); ++t)
        EXPECT_EQ(a.textures[t].rgba8, b.textures[t].rgba8);
    EXPECT_EQ(a.instances.size(), b.instances.size());
    EXPECT_EQ(a.lights.size(), b.lights.size());
}

TEST(GltfFromMemory, GltfWithExternalFilesMatchesTheFileOnDisk) {
    GBR_REQUIRE_SAMPLES();
    // TwoSidedPlane names a .bin buffer and three PNG images by uri.
    const fs::path file = sample("TwoSidedPlane", "TwoSidedPlane.gltf");
    auto from_disk = loadScene(file, {});
    ASSERT_TRUE(from_disk) << from_disk.error().message;
    auto from_memory = loadGltfSceneFromMemory(readFile(file), "TwoSidedPlane.gltf",
                                               folderInMemory(file.parent_path()));
    ASSERT_TRUE(from_memory) << from_memory.error().message;
    // Base colour, metallic-roughness and normal map: all three images are kept (metallic
    // and roughness are sampled per pixel, docs/gltf.md).
    EXPECT_EQ(from_memory->textures.size(), 3u);
    expectSameScene(*from_disk, *from_memory);
}

TEST(GltfFromMemory, GlbMatchesTheFileOnDisk) {
    GBR_REQUIRE_SAMPLES();
    const fs::path file = sample("BoxTextured", "BoxTextured.glb");
    auto from_disk = loadScene(file, {});
    ASSERT_TRUE(from_disk) << from_disk.error().message;
    auto from_memory = loadGltfSceneFromMemory(readFile(file), "BoxTextured.glb", gltf::MemoryFileSet{});
    ASSERT_TRUE(from_memory) << from_memory.error().message;
    expectSameScene(*from_disk, *from_memory);
}

TEST(GltfFromMemory, AFileMissingFromTheSetIsNamed) {
    GBR_REQUIRE_SAMPLES();
    const fs::path file = sample("TwoSidedPlane", "TwoSidedPlane.gltf");
    auto r = loadGltfSceneFromMemory(readFile(file), "plane.gltf", gltf::MemoryFileSet{});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ExitCode::BadInput);
    EXPECT_EQ(r.error().message.rfind("plane.gltf: buffers[0]: file '", 0), 0u)
        << r.error().message;
    EXPECT_NE(r.error().message.find("not found"), std::string::npos) << r.error().message;
}

TEST(GltfFileSets, DotSlashNamesTheSameFile) {
    gltf::MemoryFileSet files;
    files.add("a b.bin", "1234");
    EXPECT_EQ(files.size("./a b.bin"), 4u);
    EXPECT_EQ(files.size("a b.bin"), 4u);
    EXPECT_FALSE(files.size("b.bin"));
    ASSERT_TRUE(files.read("./a b.bin"));
    EXPECT_EQ(*files.read("./a b.bin"), "1234");
    EXPECT_FALSE(files.read("missing.bin"));
}

TEST(GltfFileSets, AFolderOnDiskOffersOnlyRegularFiles) {
    TempDir dir;
    writeFile(dir / "data.bin", "abc");
    fs::create_directories(dir / "folder.bin");
    const gltf::FolderFileSet files(dir.path());
    EXPECT_EQ(files.size("data.bin"), 3u);
    EXPECT_EQ(files.size("./data.bin"), 3u);
    // A folder (or /dev/zero, a fifo) has no size to check and may never end: absent.
    EXPECT_FALSE(files.size("folder.bin"));
    EXPECT_FALSE(files.size("/dev/zero"));
}

ImageRGBA gradient(int width, int height) {
    ImageRGBA image{width, height, std::vector<float>(std::size_t(width) * height * 4)};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c)
                image.at(x, y)[c] = float(x) * 0.25f + float(y) * 1e-3f + float(c);
    return image;
}

TEST(ImageFromMemory, ExrReadInBandsMatchesWhatWasWritten) {
    TempDir dir;
    // 48 pixels * 16 bytes a row: the first band (256 KiB) holds 336 rows (whole 16-row ZIP
    // chunks) and the bands then double, so 3000 rows take four bands, the last one partial.
    const ImageRGBA image = gradient(48, 3000);
    const fs::path file = dir / "tall.exr";
    ASSERT_TRUE(writeExr(file, image, /*half=*/false));
    auto from_disk = readImage(file);
    ASSERT_TRUE(from_disk) << from_disk.error().message;
    auto from_memory = readImageFromMemory(readFile(file), "tall.exr");
    ASSERT_TRUE(from_memory) << from_memory.error().message;
    // FLOAT channels round-trip exactly.
    EXPECT_EQ(from_disk->pixels, image.pixels);
    EXPECT_EQ(from_memory->pixels, image.pixels);

    auto channels = readExrChannelsFromMemory(readFile(file), "tall.exr");
    ASSERT_TRUE(channels) << channels.error().message;
    const ImageChannel* g = channels->find("G");
    ASSERT_NE(g, nullptr);
    ASSERT_EQ(g->values.size(), std::size_t(48) * 3000);
    for (std::size_t i = 0; i < g->values.size(); ++i)
        ASSERT_EQ(g->values[i], image.pixels[i * 4 + 1]) << "pixel " << i;
}

TEST(ImageFromMemory, PngMatchesTheFileOnDisk) {
    TempDir dir;
    const fs::path file = dir / "small.png";
    ASSERT_TRUE(writePng(file, gradient(7, 5), PngEncoding{}));
    auto from_disk = readImage(file);
    auto from_memory = readImageFromMemory(readFile(file), "small.png");
    ASSERT_TRUE(from_disk && from_memory);
    EXPECT_EQ(from_disk->pixels, from_memory->pixels);
}

TEST(ImageFromMemory, TruncatedExrIsRefused) {
    TempDir dir;
    const fs::path file = dir / "full.exr";
    ASSERT_TRUE(writeExr(file, gradient(40, 400), false));
    const std::string bytes = readFile(file);
    for (std::size_t keep : {std::size_t(3), std::size_t(40), bytes.size() / 2, bytes.size() - 1}) {
        auto r = readImageFromMemory(bytes.substr(0, keep), "cut.exr");
        ASSERT_FALSE(r) << keep << " bytes";
        EXPECT_EQ(r.error().message.rfind("cut.exr: ", 0), 0u) << r.error().message;
    }
}

// Finding: OpenEXR 3.1 allocates a header attribute at its declared size before reading it
// (2 GiB for a 392-byte file); gbr now checks the sizes against the file first.
TEST(FuzzFindings, ExrAttributeLargerThanTheFileIsRefusedBeforeAllocation) {
    const std::string bytes = readFile(kRegressions / "image/exr-attribute-declares-gigabytes-2.exr");
    auto r = readImageFromMemory(bytes, "attr.exr");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ExitCode::BadInput);
    EXPECT_NE(r.error().message.find("more than the file holds"), std::string::npos)
        << r.error().message;
    auto channels = readExrChannelsFromMemory(bytes, "attr.exr");
    ASSERT_FALSE(channels);
    EXPECT_NE(channels.error().message.find("more than the file holds"), std::string::npos);
}

// Finding: OpenEXR 3.1 sizes its line buffers by the data window before gbr could check it; a
// window 2 million pixels wide (in 583 bytes) took 10 s of allocating under ASan.
TEST(FuzzFindings, ExrDataWindowIsCheckedBeforeOpenExrOpensTheFile) {
    const std::string bytes = readFile(kRegressions / "image/exr-data-window-2-million-wide.exr");
    auto r = readImageFromMemory(bytes, "wide.exr");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message,
              "wide.exr: image size 2097165x7 is outside 1..16384 per side (dataWindow of part 0)");
}

// Finding: stb copies an unknown PNG chunk's raw type bytes into its failure reason; one was
// a newline, which split the error message.
TEST(FuzzFindings, PngChunkTypeBytesArePrintedAsPrintableText) {
    const std::string bytes =
        readFile(kRegressions / "image/png-unknown-chunk-type-with-newline.png");
    for (const auto& message :
         {readImageFromMemory(bytes, "chunk.png").error().message,
          decodeTextureMemory(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                              "chunk.png", true)
              .error()
              .message}) {
        EXPECT_NE(message.find("PNG chunk not known"), std::string::npos) << message;
        for (char c : message)
            EXPECT_TRUE((c >= 0x20 && c != 0x7f) || c < 0) << int(c) << " in " << message;
    }
}

// Found while fuzzing the scene parser: a string from the file quoted in a message split it
// over two lines (and could carry terminal escapes).
TEST(FuzzFindings, StringsQuotedFromAFileStayOnOneLine) {
    auto r = parseSceneJson(R"({"format": "gbr-scene/1", "materials": {"a": {"model": "x\ny\u001b"}}})",
                            "nl.json", "", {});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message,
              "nl.json: materials.a.model: unknown model 'x\\ny\\x1b' (expected phong or toon)");
    gltf::MemoryFileSet none;
    auto g = loadGltfSceneFromMemory(
        R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "a\nb.bin", "byteLength": 4}]})",
        "nl.gltf", none);
    ASSERT_FALSE(g);
    EXPECT_EQ(g.error().message, "nl.gltf: buffers[0]: file 'a\\nb.bin' not found");
}

// Found while triaging the glTF fuzzer's slow inputs: a 300-byte file whose POSITION accessor
// has no bufferView and 2^25 elements decoded to 5 GB of zero vertices in a minute.
TEST(FuzzFindings, AccessorsWithoutDataHaveASmallCountLimit) {
    const std::string bytes =
        readFile(kRegressions / "gltf/position-accessor-without-data-2e25.gltf");
    auto r = loadGltfSceneFromMemory(bytes, "zeros.gltf", gltf::MemoryFileSet{});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message,
              "zeros.gltf: meshes[0].primitives[0]: accessors[0] (POSITION): count 33554432 "
              "without a bufferView is absurd (limit 1048576)");
}

// Finding: stb's Radiance (.hdr) decoder never returns on this file; textures now go to stb
// only when they are PNG or JPEG.
TEST(FuzzFindings, TexturesOtherThanPngOrJpegAreRefusedUndecoded) {
    const std::string bytes = readFile(kRegressions / "image/radiance-hdr-rle-endless-loop.hdr");
    auto r = decodeTextureMemory(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                                 "loop.hdr", true);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message, "loop.hdr: cannot decode image (not PNG or JPEG data)");
}

}  // namespace
}  // namespace gbr::test
