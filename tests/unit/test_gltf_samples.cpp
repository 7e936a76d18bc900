// The Khronos sample models load, and a few of their properties stated independently of the
// importer (from the models' READMEs or read straight from their JSON and binary data).
#include "test_gltf_util.h"

#include <algorithm>
#include <numbers>
#include <set>

namespace gbr::test {
namespace {

struct SampleCase {
    const char* model;
    const char* file;
    std::size_t min_triangles;
    std::size_t max_triangles;
};

// Triangle ranges: from each model's description (Box 12, Triangle 1, ...), wide enough that
// flat-normal unwelding or strip conversion cannot move them out, tight enough to catch a
// loader that drops or duplicates primitives.
const SampleCase kSamples[] = {
    {"AlphaBlendModeTest", "AlphaBlendModeTest.glb", 20, 5000},
    {"Box", "Box.glb", 12, 12},
    {"BoxTextured", "BoxTextured.glb", 12, 12},
    {"BoxVertexColors", "BoxVertexColors.glb", 12, 12},
    {"Cameras", "Cameras.gltf", 2, 2},
    {"CesiumMilkTruck", "CesiumMilkTruck.glb", 1000, 10000},
    {"DamagedHelmet", "DamagedHelmet.glb", 15452,
     15452},  // the README says 46k; the file has 15452
    {"Duck", "Duck.glb", 4000, 4300},
    {"MeshPrimitiveModes", "MeshPrimitiveModes.gltf", 3, 100},
    {"MetalRoughSpheresNoTextures", "MetalRoughSpheresNoTextures.glb", 1000000, 1100000},
    {"MultiUVTest", "MultiUVTest.glb", 1, 100000},
    {"NormalTangentTest", "NormalTangentTest.glb", 100, 100000},
    {"SimpleMeshes", "SimpleMeshes.gltf", 2, 2},
    {"SimpleSparseAccessor", "SimpleSparseAccessor.gltf", 12, 12},
    {"TextureTransformTest", "TextureTransformTest.gltf", 2, 1000},
    {"Triangle", "Triangle.gltf", 1, 1},
    {"TriangleWithoutIndices", "TriangleWithoutIndices.gltf", 1, 1},
    {"TwoSidedPlane", "TwoSidedPlane.gltf", 2, 2},
};

std::size_t instancedTriangles(const Scene& s) {
    std::size_t n = 0;
    for (const Instance& i : s.instances)
        n += s.meshes[static_cast<std::size_t>(i.mesh)].triangle_count();
    return n;
}

Scene load(const std::string& model, const std::string& file, bool as_scene = true) {
    auto scene = importFile(sample(model, file), as_scene);
    EXPECT_TRUE(scene.has_value()) << (scene ? "" : scene.error().message);
    return scene ? std::move(*scene) : Scene{};
}

TEST(GltfSamples, EveryModelLoadsWithValidData) {
    GBR_REQUIRE_SAMPLES();
    for (const SampleCase& c : kSamples) {
        SCOPED_TRACE(c.model);
        auto scene = importFile(sample(c.model, c.file), true);
        ASSERT_TRUE(scene.has_value()) << scene.error().message;
        expectValidScene(*scene, c.model);
        const std::size_t tris = instancedTriangles(*scene);
        EXPECT_GE(tris, c.min_triangles);
        EXPECT_LE(tris, c.max_triangles);
        EXPECT_FALSE(scene->lights.empty());  // the file's own or the default one
    }
}

TEST(GltfSamples, MeshPrimitiveModesNamesTheSkippedModesOnce) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("MeshPrimitiveModes", "MeshPrimitiveModes.gltf");
    const auto named =
        std::count_if(s.warnings.begin(), s.warnings.end(), [](const std::string& w) {
            return w.find("POINTS") != std::string::npos && w.find("LINES") != std::string::npos &&
                   w.find("MeshPrimitiveModes.gltf") != std::string::npos;
        });
    EXPECT_EQ(named, 1);
}

TEST(GltfSamples, BoxHasTwelveTriangles) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("Box", "Box.glb");
    EXPECT_EQ(instancedTriangles(s), 12u);
    ASSERT_EQ(s.materials.size(), 2u);  // the default + the box's own
    EXPECT_TRUE(s.warnings.empty());
}

TEST(GltfSamples, BoxVertexColorsHasVertexColours) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("BoxVertexColors", "BoxVertexColors.glb");
    ASSERT_FALSE(s.meshes.empty());
    EXPECT_TRUE(s.meshes[0].has_vertex_colors);
    std::set<std::tuple<float, float, float>> colours;
    for (const Vertex& v : s.meshes[0].vertices) colours.insert({v.color.r, v.color.g, v.color.b});
    EXPECT_GT(colours.size(), 1u);
}

TEST(GltfSamples, BoxTexturedHasDecodedBaseTexture) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("BoxTextured", "BoxTextured.glb");
    const Material& m = s.materials[static_cast<std::size_t>(s.meshes[0].material)];
    ASSERT_TRUE(m.base_texture.valid());
    const Texture& t = s.textures[static_cast<std::size_t>(m.base_texture.texture)];
    EXPECT_TRUE(t.srgb);
    EXPECT_GT(t.width, 1);
    EXPECT_GT(t.height, 1);
    ASSERT_EQ(t.rgba8.size(), std::size_t(t.width) * t.height * 4);
    const bool varied = std::any_of(t.rgba8.begin(), t.rgba8.end(),
                                    [&](std::uint8_t b) { return b != t.rgba8[0]; });
    EXPECT_TRUE(varied) << "decoded pixels should not be one flat value";
}

TEST(GltfSamples, TwoSidedPlaneIsDoubleSided) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("TwoSidedPlane", "TwoSidedPlane.gltf");
    EXPECT_TRUE(s.materials[static_cast<std::size_t>(s.meshes[0].material)].double_sided);
}

TEST(GltfSamples, AlphaBlendModeTestHasMaskAndBlend) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("AlphaBlendModeTest", "AlphaBlendModeTest.glb");
    std::set<AlphaMode> modes;
    for (const Material& m : s.materials) modes.insert(m.alpha_mode);
    EXPECT_TRUE(modes.contains(AlphaMode::Mask));
    EXPECT_TRUE(modes.contains(AlphaMode::Blend));
    EXPECT_TRUE(modes.contains(AlphaMode::Opaque));
    for (const Material& m : s.materials)
        if (m.alpha_mode == AlphaMode::Mask) {
            EXPECT_FALSE(m.transparent()) << m.name;
        }
}

TEST(GltfSamples, CamerasTakesTheFirstCameraFromTheFile) {
    GBR_REQUIRE_SAMPLES();
    const json doc = json::parse(readFile(sample("Cameras", "Cameras.gltf")));
    const json& cam0 = doc["cameras"][0]["perspective"];
    const Scene s = load("Cameras", "Cameras.gltf", true);
    EXPECT_EQ(s.camera.projection, Projection::Perspective);
    EXPECT_NEAR(s.camera.fov_y_deg, cam0["yfov"].get<double>() * 180.0 / std::numbers::pi, 1e-9);
    EXPECT_NEAR(s.camera.near, cam0["znear"].get<double>(), 1e-12);
    EXPECT_NEAR(s.camera.far, cam0["zfar"].get<double>(), 1e-12);
    // The node carrying camera 0 has only a translation: the camera sits there looking down -Z.
    for (const json& n : doc["nodes"])
        if (n.contains("camera") && n["camera"] == 0) {
            EXPECT_NEAR(s.camera.position.x, n["translation"][0].get<double>(), 1e-12);
            EXPECT_NEAR(s.camera.position.y, n["translation"][1].get<double>(), 1e-12);
            EXPECT_NEAR(s.camera.position.z, n["translation"][2].get<double>(), 1e-12);
        }
    EXPECT_NEAR(s.camera.forward.z, -1.0, 1e-12);
    EXPECT_NEAR(s.camera.up.y, 1.0, 1e-12);
    EXPECT_EQ(s.image.width, s.image.height);  // aspectRatio 1

    Scene plain;  // without as_scene the camera is left alone
    ASSERT_TRUE(appendGltf(plain, sample("Cameras", "Cameras.gltf"), {}));
    EXPECT_EQ(plain.camera.fov_y_deg, Camera{}.fov_y_deg);
    EXPECT_TRUE(plain.lights.empty());
}

TEST(GltfSamples, SimpleSparseAccessorAppliesTheSparseValues) {
    GBR_REQUIRE_SAMPLES();
    // Read the sparse substitution straight from the JSON and the .bin.
    const json doc =
        json::parse(readFile(sample("SimpleSparseAccessor", "SimpleSparseAccessor.gltf")));
    const std::string bin = readFile(sample("SimpleSparseAccessor", "SimpleSparseAccessor.bin"));
    const int pos_acc = doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    const json& acc = doc["accessors"][pos_acc];
    const json& sp = acc["sparse"];
    const auto viewStart = [&](int view, int extra) {
        return doc["bufferViews"][view].value("byteOffset", 0) + extra;
    };
    const int n = sp["count"];
    ASSERT_EQ(sp["indices"]["componentType"].get<int>(), 5123);
    const int base = viewStart(acc["bufferView"], acc.value("byteOffset", 0));
    const int idx0 = viewStart(sp["indices"]["bufferView"], sp["indices"].value("byteOffset", 0));
    const int val0 = viewStart(sp["values"]["bufferView"], sp["values"].value("byteOffset", 0));

    const Scene s = load("SimpleSparseAccessor", "SimpleSparseAccessor.gltf");
    const auto has = [&](const glm::vec3& p) {
        for (const Vertex& v : s.meshes[0].vertices)
            if (glm::length(v.position - p) < 1e-6f) return true;
        return false;
    };
    for (int k = 0; k < n; ++k) {
        std::uint16_t target = 0;
        std::memcpy(&target, bin.data() + idx0 + 2 * k, 2);
        glm::vec3 replaced, original;
        std::memcpy(&replaced, bin.data() + val0 + 12 * k, 12);
        std::memcpy(&original, bin.data() + base + 12 * target, 12);
        ASSERT_GT(glm::length(replaced - original), 1e-3f)
            << "the sample should displace vertex " << target;
        EXPECT_TRUE(has(replaced)) << "sparse value for vertex " << target << " missing";
        EXPECT_FALSE(has(original)) << "vertex " << target << " kept its dense position";
    }
}

TEST(GltfSamples, DamagedHelmetMaterialUsesAllItsTextures) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("DamagedHelmet", "DamagedHelmet.glb");
    const Mesh& mesh = s.meshes[0];
    const Material& m = s.materials[static_cast<std::size_t>(mesh.material)];
    EXPECT_TRUE(m.base_texture.valid());
    EXPECT_TRUE(m.normal_texture.valid());
    EXPECT_TRUE(m.emissive_texture.valid());
    EXPECT_TRUE(s.textures[static_cast<std::size_t>(m.base_texture.texture)].srgb);
    EXPECT_TRUE(s.textures[static_cast<std::size_t>(m.emissive_texture.texture)].srgb);
    EXPECT_FALSE(s.textures[static_cast<std::size_t>(m.normal_texture.texture)].srgb);
    EXPECT_TRUE(mesh.has_tangents);  // computed: the normal map needs them
    // Metal parts and rough parts: sampled per pixel from the metallicRoughness texture.
    ASSERT_TRUE(m.metallic_roughness_texture.valid());
    EXPECT_FALSE(s.textures[static_cast<std::size_t>(m.metallic_roughness_texture.texture)].srgb);
}

TEST(GltfSamples, MultiUVTestUsesTexcoord1) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("MultiUVTest", "MultiUVTest.glb");
    bool uses_uv1 = false;
    for (const Material& m : s.materials)
        for (const TextureRef* t : {&m.base_texture, &m.normal_texture, &m.emissive_texture})
            uses_uv1 |= t->valid() && t->texcoord == 1;
    EXPECT_TRUE(uses_uv1);
    bool uv1_data = false;
    for (const Vertex& v : s.meshes[0].vertices) uv1_data |= v.uv1 != v.uv0;
    EXPECT_TRUE(uv1_data);
}

TEST(GltfSamples, TextureTransformTestIsSupported) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("TextureTransformTest", "TextureTransformTest.gltf");
    int transformed = 0;
    for (const Material& m : s.materials) transformed += m.base_texture.has_uv_transform();
    EXPECT_GE(transformed, 4);
    for (const std::string& w : s.warnings)
        EXPECT_EQ(w.find("KHR_texture_transform"), std::string::npos) << w;
}

TEST(GltfSamples, NormalMappedMeshesHaveTangents) {
    GBR_REQUIRE_SAMPLES();
    // NormalTangentTest stores none (they are computed); TwoSidedPlane stores its own.
    for (const auto& [model, file] : {std::pair{"NormalTangentTest", "NormalTangentTest.glb"},
                                      std::pair{"TwoSidedPlane", "TwoSidedPlane.gltf"}}) {
        const Scene s = load(model, file);
        for (const Mesh& m : s.meshes) EXPECT_TRUE(m.has_tangents) << m.name;
    }
}

TEST(GltfSamples, MetalRoughSpheresSpanTheMetallicRange) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("MetalRoughSpheresNoTextures", "MetalRoughSpheresNoTextures.glb");
    double lo = 1, hi = 0;
    for (std::size_t i = 1; i < s.materials.size(); ++i) {
        lo = std::min(lo, s.materials[i].metallic);
        hi = std::max(hi, s.materials[i].metallic);
    }
    EXPECT_LT(lo, 0.1);
    EXPECT_GT(hi, 0.9);
}

TEST(GltfSamples, FileWithoutLightsGetsTheDefaultRigAndSaysSo) {
    GBR_REQUIRE_SAMPLES();
    const Scene s = load("Box", "Box.glb", true);
    ASSERT_EQ(s.lights.size(), 3u);  // key, fill, rim (tests/unit/test_framing_camera.cpp)
    EXPECT_TRUE(s.default_lights);
    EXPECT_EQ(s.lights[0].type, LightType::Directional);
    EXPECT_GT(s.ambient.r, 0.0);
    EXPECT_GT(s.image.background.r, 0.0) << "a neutral grey, not black";
    EXPECT_EQ(s.image.background.r, s.image.background.b);
    EXPECT_FALSE(s.notes.empty());
    // The framing camera sees the whole box: every corner in front of the eye, inside the
    // vertical field of view.
    EXPECT_TRUE(s.framing_camera);
    const glm::dvec3 right = glm::normalize(glm::cross(s.camera.forward, s.camera.up));
    const glm::dvec3 up = glm::cross(right, s.camera.forward);
    const double tan_half = std::tan(s.camera.fov_y_deg * std::numbers::pi / 360.0);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner((c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 : -0.5);
        const glm::dvec3 d = corner - s.camera.position;
        const double depth = glm::dot(d, s.camera.forward);
        EXPECT_GT(depth, s.camera.near);
        EXPECT_LE(std::abs(glm::dot(d, up)), tan_half * depth);
    }
    EXPECT_GT(glm::dot(s.lights[0].direction, s.camera.forward), 0.0);  // lights what is seen
}

TEST(GltfSamples, ObjectNumbersFollowTheInstancesAlreadyThere) {
    GBR_REQUIRE_SAMPLES();
    Scene s;
    ASSERT_TRUE(appendGltf(s, sample("Box", "Box.glb"), {}));
    ASSERT_TRUE(appendGltf(s, sample("Box", "Box.glb"), {}));
    ASSERT_EQ(s.instances.size(), 2u);
    EXPECT_NE(s.instances[0].object, s.instances[1].object);
    GltfImportOptions fixed;
    fixed.object = 7;
    fixed.material_override = 0;
    ASSERT_TRUE(appendGltf(s, sample("CesiumMilkTruck", "CesiumMilkTruck.glb"), fixed));
    for (std::size_t i = 2; i < s.instances.size(); ++i) {
        EXPECT_EQ(s.instances[i].object, 7);
        EXPECT_EQ(s.instances[i].material_override, 0);
    }
    EXPECT_TRUE(s.lights.empty());
}

}  // namespace
}  // namespace gbr::test
