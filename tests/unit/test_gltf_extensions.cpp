// Required and Draco-compressed glTF extensions are named (SPEC 3, docs/gltf.md), checked on the
// file's JSON before tinygltf parses it: tinygltf 2.7 would stop at a Draco primitive's
// accessors with "accessor[N] invalid bufferView", which names neither Draco nor the cause.
#include "test_gltf_util.h"

#include "scene/gltf_extensions.h"

namespace gbr::test {
namespace {

constexpr const char* kDraco = "KHR_draco_mesh_compression";

// The quad as a Draco encoder writes it: the accessors keep their counts and types but lose
// their bufferViews, and the primitive's extension points at the compressed bytes instead.
GltfWriter dracoQuad(bool required) {
    GltfWriter w = quadWriter();
    for (auto& accessor : w.doc["accessors"]) accessor.erase("bufferView");
    json& primitive = w.doc["meshes"][0]["primitives"][0];
    primitive["extensions"][kDraco] = json{{"bufferView", 0}, {"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}};
    w.doc["extensionsUsed"] = json::array({kDraco});
    if (required) w.doc["extensionsRequired"] = json::array({kDraco});
    return w;
}

std::string errorOf(const fs::path& file) {
    auto scene = importFile(file);
    if (scene) return "(loaded)";
    EXPECT_EQ(scene.error().code, ExitCode::BadInput);
    EXPECT_EQ(scene.error().message.find('\n'), std::string::npos) << scene.error().message;
    EXPECT_EQ(scene.error().message.rfind(file.string() + ": ", 0), 0u) << scene.error().message;
    return scene.error().message;
}

TEST(GltfExtensions, DracoCompressedAndRequiredNamesTheExtensionNotTheAccessor) {
    TempDir dir;
    for (const fs::path& file : {dracoQuad(true).writeGlb(dir.path(), "draco"),
                                 dracoQuad(true).writeGltf(dir.path(), "draco")}) {
        const std::string message = errorOf(file);
        EXPECT_NE(message.find(": extensionsRequired: unsupported extension KHR_draco_mesh_compression"),
                  std::string::npos) << message;
        EXPECT_NE(message.find("no Draco decoder"), std::string::npos) << message;
        EXPECT_EQ(message.find("invalid bufferView"), std::string::npos) << message;
    }
}

TEST(GltfExtensions, DracoWithoutFallbackButNotRequiredNamesThePrimitive) {
    TempDir dir;
    const std::string message = errorOf(dracoQuad(false).writeGlb(dir.path(), "used"));
    EXPECT_NE(message.find(": meshes[0].primitives[0]: compressed with KHR_draco_mesh_compression "
                           "and no uncompressed fallback"),
              std::string::npos) << message;
}

TEST(GltfExtensions, DracoWithAnUncompressedFallbackLoadsWithOneWarning) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["meshes"][0]["primitives"][0]["extensions"][kDraco] = json{{"bufferView", 0}, {"attributes", json::object()}};
    w.doc["extensionsUsed"] = json::array({kDraco});
    auto scene = importFile(w.writeGlb(dir.path(), "fallback"));
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->meshes.size(), 1u);
    std::size_t naming = 0;
    for (const std::string& warning : scene->warnings) naming += warning.find(kDraco) != std::string::npos;
    EXPECT_EQ(naming, 1u);
}

TEST(GltfExtensions, EveryUnsupportedRequiredExtensionIsListedAndSupportedOnesAreNot) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["extensionsUsed"] = json::array({"KHR_texture_transform", "EXT_meshopt_compression", kDraco});
    w.doc["extensionsRequired"] = json::array({"KHR_texture_transform", "EXT_meshopt_compression", kDraco});
    const std::string message = errorOf(w.writeGlb(dir.path(), "two"));
    EXPECT_NE(message.find("EXT_meshopt_compression"), std::string::npos) << message;
    EXPECT_NE(message.find(kDraco), std::string::npos) << message;
    EXPECT_EQ(message.find("KHR_texture_transform"), std::string::npos) << message;
}

TEST(GltfExtensions, SupportedRequiredExtensionLoads) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["extensionsUsed"] = json::array({"KHR_mesh_quantization"});
    w.doc["extensionsRequired"] = json::array({"KHR_mesh_quantization"});
    auto scene = importFile(w.writeGlb(dir.path(), "quantized"));
    EXPECT_TRUE(scene) << scene.error().message;
}

TEST(GltfExtensions, MalformedExtensionListsAreLeftToTheOtherChecks) {
    // Not an array, or entries that are not strings: no crash, and no claim about extensions.
    EXPECT_TRUE(gltf::checkRequiredExtensions("f.gltf", json{{"extensionsRequired", 3}}));
    EXPECT_TRUE(gltf::checkRequiredExtensions("f.gltf", json{{"extensionsRequired", json::array({1, nullptr})}}));
    EXPECT_TRUE(gltf::checkRequiredExtensions("f.gltf", json::array()));
    EXPECT_TRUE(gltf::checkRequiredExtensions(
        "f.gltf", json{{"meshes", json::array({json{{"primitives", json::array({json{{"extensions", {{kDraco, 1}}}, {"indices", 99}}})}}})}}));
}

}  // namespace
}  // namespace gbr::test
