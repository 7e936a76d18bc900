// Broken and hostile glTF files, made here: each must end in one line "FILE: ELEMENT: problem"
// with exit code 2, never a crash, and leave the scene it was appended to unchanged.
#include "test_gltf_util.h"

#include <stb/stb_image_write.h>

#include <limits>

namespace gbr::test {
namespace {

class GltfBroken : public ::testing::Test {
protected:
    TempDir dir;

    // Appends `file` to a scene holding one material and one instance, expects failure, checks
    // the message's shape and that the scene did not change; returns the message.
    std::string expectError(const fs::path& file, std::initializer_list<std::string> parts) {
        Scene scene;
        scene.materials.push_back(Material{.name = "default"});
        scene.meshes.push_back(Mesh{});
        scene.instances.push_back(Instance{});
        GltfImportOptions options;
        options.as_scene = true;
        auto r = appendGltf(scene, file, options);
        if (r) {
            ADD_FAILURE() << file << " loaded but should not";
            return {};
        }
        const std::string& msg = r.error().message;
        if (std::getenv("GBR_TEST_PRINT")) std::printf("MSG %s\n", msg.c_str());
        EXPECT_EQ(r.error().code, ExitCode::BadInput) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
        EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << "starts with the file: " << msg;
        for (const std::string& p : parts)
            EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' in: " << msg;
        EXPECT_EQ(scene.materials.size(), 1u);
        EXPECT_EQ(scene.meshes.size(), 1u);
        EXPECT_EQ(scene.instances.size(), 1u);
        EXPECT_TRUE(scene.lights.empty());
        EXPECT_TRUE(scene.textures.empty());
        return msg;
    }
};

TEST_F(GltfBroken, MissingFile) { expectError(dir / "nothere.glb", {}); }

TEST_F(GltfBroken, EmptyFile) {
    writeFile(dir / "empty.gltf", "");
    expectError(dir / "empty.gltf", {"JSON"});
}

TEST_F(GltfBroken, TruncatedGlb) {
    const std::string bytes = quadWriter().glb();
    writeFile(dir / "cut.glb", bytes.substr(0, bytes.size() / 2));
    expectError(dir / "cut.glb", {"GLB header", "truncated"});
    writeFile(dir / "tiny.glb", bytes.substr(0, 10));
    expectError(dir / "tiny.glb", {"GLB header"});
}

TEST_F(GltfBroken, CorruptGlbHeader) {
    std::string bytes = quadWriter().glb();
    bytes[3] = 'X';  // magic
    writeFile(dir / "magic.glb", bytes);
    expectError(dir / "magic.glb", {"GLB header", "magic"});
    bytes = quadWriter().glb();
    bytes[4] = 3;  // version
    writeFile(dir / "version.glb", bytes);
    expectError(dir / "version.glb", {"GLB header", "version 3"});
    bytes = quadWriter().glb();
    bytes[12] = '\xff';  // JSON chunk length runs past the end
    bytes[13] = '\xff';
    writeFile(dir / "chunk.glb", bytes);
    expectError(dir / "chunk.glb", {"GLB header", "JSON chunk"});
}

TEST_F(GltfBroken, InvalidJson) {
    writeFile(dir / "bad.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [ }\n");
    expectError(dir / "bad.gltf", {"JSON", "line 3"});
}

TEST_F(GltfBroken, MissingExternalBuffer) {
    const fs::path file = quadWriter().writeGltf(dir.path(), "nobuf");
    fs::remove(dir / "nobuf.bin");
    expectError(file, {"nobuf.bin"});
}

TEST_F(GltfBroken, BufferShorterThanDeclared) {
    const fs::path file = quadWriter().writeGltf(dir.path(), "short");
    const std::string bin = readFile(dir / "short.bin");
    writeFile(dir / "short.bin", bin.substr(0, bin.size() - 8));
    expectError(file, {"short.bin"});
}

TEST_F(GltfBroken, AccessorOutOfRange) {
    GltfWriter w = quadWriter();
    w.doc["accessors"][0]["count"] = 40;  // POSITION: 4 vertices in its view
    const fs::path file = w.writeGlb(dir.path(), "acc");
    expectError(
        file, {"meshes[0].primitives[0]", "accessors[0]", "exceeds bufferViews[0].byteLength 48"});
}

TEST_F(GltfBroken, AccessorOffsetBeyondView) {
    GltfWriter w = quadWriter();
    w.doc["accessors"][1]["byteOffset"] = 1000;
    expectError(w.writeGlb(dir.path(), "off"),
                {"meshes[0].primitives[0]", "accessors[1] (TEXCOORD_0)"});
}

TEST_F(GltfBroken, BufferViewBeyondBuffer) {
    GltfWriter w = quadWriter();
    w.doc["bufferViews"][0]["byteLength"] = 100000;
    const std::string bytes = w.glb();
    writeFile(dir / "view.glb", bytes);
    expectError(dir / "view.glb", {"bufferViews[0]"});
}

TEST_F(GltfBroken, AbsurdAccessorCount) {
    GltfWriter w = quadWriter();
    w.doc["accessors"][0]["count"] = std::uint64_t{1} << 62;
    expectError(w.writeGlb(dir.path(), "absurd"),
                {"accessors[0]", "meshes[0].primitives[0]", "exceeds"});
    GltfWriter u = quadWriter();
    u.doc["accessors"][0].erase("bufferView");  // zeros: the count cannot be checked against data
    u.doc["accessors"][0]["count"] = std::uint64_t{1} << 40;
    expectError(u.writeGlb(dir.path(), "unbacked"), {"accessors[0]", "absurd"});
}

TEST_F(GltfBroken, IndexOutOfRange) {
    GltfWriter w;
    const int pos = w.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    const int idx = w.indices({0, 1, 2, 0, 2, 9});
    w.mesh(json{{"POSITION", pos}}, idx);
    w.scene({w.node(json{{"mesh", 0}})});
    expectError(w.writeGlb(dir.path(), "index"),
                {"meshes[0].primitives[0]", "accessors[1] (indices)", "index 9", "vertex count 4"});
}

TEST_F(GltfBroken, NaNInPositions) {
    GltfWriter w;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const int pos = w.floats({0, 0, 0, 1, nan, 0, 1, 1, 0}, "VEC3");
    w.mesh(json{{"POSITION", pos}});
    w.scene({w.node(json{{"mesh", 0}})});
    expectError(w.writeGlb(dir.path(), "nan"),
                {"meshes[0].primitives[0]", "accessors[0] (POSITION)", "element 1", "NaN"});
}

TEST_F(GltfBroken, InfinityInNormals) {
    GltfWriter w = quadWriter();
    std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, std::numeric_limits<float>::infinity(),
                               0, 0, 1};
    const int n = w.floats(normals, "VEC3");
    w.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = n;
    expectError(w.writeGlb(dir.path(), "inf"), {"NORMAL", "infinite"});
}

TEST_F(GltfBroken, NodeCycle) {
    GltfWriter w = quadWriter();
    w.doc["nodes"][0]["children"] = json::array({1});
    w.node(json{{"children", json::array({0})}});
    expectError(w.writeGlb(dir.path(), "cycle"), {"nodes[0]", "cycle"});
    GltfWriter self = quadWriter();
    self.doc["nodes"][0]["children"] = json::array({0});
    expectError(self.writeGlb(dir.path(), "self"), {"nodes[0]", "cycle"});
}

TEST_F(GltfBroken, NodeWithTwoParents) {
    GltfWriter w = quadWriter();
    const int a = w.node(json{{"children", json::array({0})}});
    const int b = w.node(json{{"children", json::array({0})}});
    w.scene({a, b});
    expectError(w.writeGlb(dir.path(), "dag"), {"nodes[0]", "twice"});
}

TEST_F(GltfBroken, AbsurdNodeDepth) {
    GltfWriter w = quadWriter();
    int child = 0;
    for (int i = 0; i < 1500; ++i) child = w.node(json{{"children", json::array({child})}});
    w.scene({child});
    expectError(w.writeGlb(dir.path(), "deep"), {"nodes[", "deeper than 1024"});
}

TEST_F(GltfBroken, MissingChildNode) {
    GltfWriter w = quadWriter();
    w.doc["nodes"][0]["children"] = json::array({42});
    expectError(w.writeGlb(dir.path(), "child"), {"nodes[0].children", "node 42"});
}

TEST_F(GltfBroken, DracoRequired) {
    GltfWriter w = quadWriter();
    w.doc["extensionsUsed"] = json::array({"KHR_draco_mesh_compression"});
    w.doc["extensionsRequired"] = json::array({"KHR_draco_mesh_compression"});
    expectError(w.writeGlb(dir.path(), "draco"),
                {"extensionsRequired", "KHR_draco_mesh_compression"});
}

TEST_F(GltfBroken, OtherRequiredExtension) {
    GltfWriter w = quadWriter();
    w.doc["extensionsUsed"] = json::array({"KHR_materials_volume"});
    w.doc["extensionsRequired"] = json::array({"KHR_materials_volume"});
    expectError(w.writeGlb(dir.path(), "req"), {"extensionsRequired", "KHR_materials_volume"});
}

// A material whose base colour texture is the image `uri`.
GltfWriter texturedQuad(const std::string& uri) {
    GltfWriter w = quadWriter();
    w.doc["images"] = json::array({json{{"uri", uri}}});
    w.doc["textures"] = json::array({json{{"source", 0}}});
    w.doc["materials"] =
        json::array({json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    w.doc["meshes"][0]["primitives"][0]["material"] = 0;
    return w;
}

TEST_F(GltfBroken, MissingImageFile) {
    GltfWriter w = texturedQuad("nothere.png");
    expectError(w.writeGltf(dir.path(), "noimg"), {"images[0]", "nothere.png", "missing"});
}

TEST_F(GltfBroken, UndecodableImage) {
    writeFile(dir / "garbage.png", std::string(64, 'x'));
    GltfWriter w = texturedQuad("garbage.png");
    expectError(w.writeGltf(dir.path(), "badimg"), {"images[0]", "cannot decode"});
}

TEST_F(GltfBroken, ImageBufferViewBeyondBuffer) {
    GltfWriter w = texturedQuad("x.png");
    const int view = w.view(std::vector<std::uint8_t>(16, 0));
    w.doc["bufferViews"][view]["byteLength"] = 1 << 20;
    w.doc["images"][0] = json{{"bufferView", view}, {"mimeType", "image/png"}};
    expectError(w.writeGlb(dir.path(), "imgview"), {"images[0]", "bufferViews["});
}

TEST_F(GltfBroken, MissingTexture) {
    // The image exists: a missing one would be reported first, before the materials are read.
    writeFile(dir / "x.png", pngBytes(2, 2, 4, std::vector<std::uint8_t>(16, 200)));
    GltfWriter w = texturedQuad("x.png");
    w.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 5;
    expectError(w.writeGltf(dir.path(), "notex"),
                {"materials[0].pbrMetallicRoughness.baseColorTexture", "texture 5"});
}

TEST_F(GltfBroken, SparseIndexOutOfRange) {
    GltfWriter w = quadWriter();
    const int idx = w.view(std::vector<std::uint16_t>{1, 7});
    const int val = w.view(std::vector<float>{0, 0, 1, 0, 0, 2});
    w.doc["accessors"][0]["sparse"] =
        json{{"count", 2},
             {"indices", {{"bufferView", idx}, {"componentType", 5123}}},
             {"values", {{"bufferView", val}}}};
    expectError(w.writeGlb(dir.path(), "sparse"), {"accessors[0] (POSITION).sparse.indices", "7"});
}

TEST_F(GltfBroken, NothingWouldRender) {
    GltfWriter w;
    const int pos = w.floats({0, 0, 0, 1, 0, 0, 1, 1, 0}, "VEC3");
    w.mesh(json{{"POSITION", pos}}, -1, -1, 0);  // POINTS
    w.scene({w.node(json{{"mesh", 0}})});
    expectError(w.writeGlb(dir.path(), "points"), {"meshes", "nothing would render", "POINTS"});
    GltfWriter empty;
    empty.scene({});
    expectError(empty.writeGlb(dir.path(), "empty"), {"scenes[0]", "nothing would render"});
}

TEST_F(GltfBroken, BadLights) {
    GltfWriter w = quadWriter();
    w.doc["extensionsUsed"] = json::array({"KHR_lights_punctual"});
    w.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array(
        {json{{"type", "spot"}, {"spot", {{"innerConeAngle", 1.0}, {"outerConeAngle", 0.5}}}}});
    w.doc["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = 0;
    expectError(w.writeGlb(dir.path(), "spot"),
                {"KHR_lights_punctual.lights[0].spot.innerConeAngle"});
    w.doc["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = 3;
    expectError(w.writeGlb(dir.path(), "nolight"),
                {"nodes[0].extensions.KHR_lights_punctual.light", "light 3"});
}

TEST_F(GltfBroken, BadCamera) {
    GltfWriter w = quadWriter();
    w.doc["cameras"] = json::array(
        {json{{"type", "perspective"}, {"perspective", {{"yfov", 0.0}, {"znear", 0.1}}}}});
    w.doc["nodes"][0]["camera"] = 0;
    expectError(w.writeGlb(dir.path(), "cam"), {"cameras[0]"});
}

TEST_F(GltfBroken, BadTransform) {
    GltfWriter w = quadWriter();
    w.doc["nodes"][0]["matrix"] = json::array({1, 0, 0});
    expectError(w.writeGlb(dir.path(), "matrix"), {"nodes[0].matrix", "16"});
    GltfWriter q = quadWriter();
    q.doc["nodes"][0]["rotation"] = json::array({0, 0, 0, 0});
    expectError(q.writeGlb(dir.path(), "quat"), {"nodes[0].rotation", "zero quaternion"});
}

TEST_F(GltfBroken, BadAttributeType) {
    GltfWriter w = quadWriter();
    w.doc["accessors"][0]["type"] = "VEC2";
    expectError(w.writeGlb(dir.path(), "type"),
                {"accessors[0] (POSITION)", "VEC2", "expected VEC3"});
}

TEST_F(GltfBroken, RandomByteFlipsNeverCrash) {
    // Not a fuzzer, but every single-byte corruption of a small GLB must end in a value.
    const std::string good = texturedQuad("x.png").glb();
    std::mt19937 rng(1234);
    for (int i = 0; i < 300; ++i) {
        std::string bytes = good;
        const std::size_t at = rng() % bytes.size();
        bytes[at] = static_cast<char>(rng());
        writeFile(dir / "flip.glb", bytes);
        Scene scene;
        GltfImportOptions options;
        options.as_scene = true;
        auto r = appendGltf(scene, dir / "flip.glb", options);
        if (!r) {
            // Missing and undecodable files come one line each (all of them in one run); every
            // line names the file first.
            std::size_t start = 0;
            const std::string& m = r.error().message;
            do {
                EXPECT_EQ(m.compare(start, (dir / "flip.glb").string().size(), (dir / "flip.glb").string()), 0)
                    << m;
                start = m.find('\n', start);
                if (start != std::string::npos) ++start;
            } while (start != std::string::npos);
        }
    }
}

}  // namespace
}  // namespace gbr::test
