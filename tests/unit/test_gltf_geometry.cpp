// Geometry import: winding under mirroring, strips and fans, generated normals and tangents,
// every attribute encoding glTF allows, transforms and instancing. Files are written here.
#include "test_gltf_util.h"

#include "scene/gltf_tangents.h"

#include <glm/gtc/matrix_transform.hpp>

#include <numbers>

namespace gbr::test {
namespace {

Scene importOk(const fs::path& file, GltfImportOptions options = {}) {
    Scene s;
    auto r = appendGltf(s, file, options);
    EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
    return s;
}

// Front faces must agree with the world-space normals, with the renderers' rule (passes'
// flip_winding, the reference's det_sign): an instance whose transform has a negative
// determinant has clockwise front faces.
void expectWindingMatchesNormals(const Scene& s) {
    for (const Instance& inst : s.instances) {
        const Mesh& m = s.meshes[static_cast<std::size_t>(inst.mesh)];
        const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(inst.transform)));
        const double det_sign = glm::determinant(glm::dmat3(inst.transform)) < 0.0 ? -1.0 : 1.0;
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            glm::dvec3 p[3];
            glm::dvec3 n(0.0);
            for (int k = 0; k < 3; ++k) {
                const Vertex& v = m.vertices[m.indices[t + static_cast<std::size_t>(k)]];
                p[k] = glm::dvec3(inst.transform * glm::dvec4(glm::dvec3(v.position), 1.0));
                n += normal_matrix * glm::dvec3(v.normal);
            }
            EXPECT_GT(det_sign * glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), n), 0.0)
                << m.name << " triangle " << t / 3;
        }
    }
}

TEST(GltfGeometry, MirroringTransformsShareTheMeshAndKeepFrontFaces) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.node(json{{"mesh", 0}, {"scale", {-1.0, 1.0, 1.0}}});
    w.node(json{{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, -2, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1}}});
    w.scene({0, 1, 2});
    const Scene s = importOk(w.writeGlb(dir.path(), "mirror"));
    ASSERT_EQ(s.instances.size(), 3u);
    EXPECT_EQ(s.meshes.size(), 1u) << "mirrors share the mesh; the renderers flip the front face";
    EXPECT_EQ(s.instances[1].mesh, s.instances[0].mesh);
    EXPECT_LT(glm::determinant(glm::dmat3(s.instances[1].transform)), 0.0);
    expectWindingMatchesNormals(s);
}

TEST(GltfGeometry, StripsAndFansBecomeTriangleLists) {
    TempDir dir;
    GltfWriter w;
    // A strip of 5 and a fan of 5 vertices, all in the XY plane with CCW winding seen from +Z.
    const int strip = w.floats({0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0}, "VEC3");
    const int strip_idx = w.indices({1, 0, 3, 2, 4});
    const int fan = w.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 0.5f, 0}, "VEC3");
    w.mesh(json{{"POSITION", strip}}, strip_idx, -1, 5);
    w.mesh(json{{"POSITION", fan}}, -1, -1, 6);
    w.scene({w.node(json{{"mesh", 0}}), w.node(json{{"mesh", 1}})});
    const Scene s = importOk(w.writeGlb(dir.path(), "strips"));
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[0].triangle_count(), 3u);
    EXPECT_EQ(s.meshes[1].triangle_count(), 3u);
    for (const Mesh& m : s.meshes)
        for (const Vertex& v : m.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f) << m.name;
    expectWindingMatchesNormals(s);
    EXPECT_TRUE(s.warnings.empty());
}

TEST(GltfGeometry, MissingNormalsAreFlat) {
    TempDir dir;
    GltfWriter w;
    // A tent: two faces meeting at a ridge, sharing the ridge vertices.
    const int pos = w.floats({0, 0, 0, 1, 0, 0, 0.5f, 1, 1, 0, 0, 2, 1, 0, 2, 0.5f, 1, 1}, "VEC3");
    const int idx = w.indices({0, 1, 2, 3, 2, 1});
    w.mesh(json{{"POSITION", pos}}, idx);
    w.scene({w.node(json{{"mesh", 0}})});
    const Scene s = importOk(w.writeGlb(dir.path(), "flat"));
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.vertices.size(), 6u) << "unwelded: three vertices per triangle";
    for (std::size_t t = 0; t < 2; ++t) {
        const glm::vec3 p0 = m.vertices[m.indices[t * 3]].position;
        const glm::vec3 face =
            glm::normalize(glm::cross(m.vertices[m.indices[t * 3 + 1]].position - p0,
                                      m.vertices[m.indices[t * 3 + 2]].position - p0));
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(
                glm::dot(m.vertices[m.indices[t * 3 + static_cast<std::size_t>(k)]].normal, face),
                1.0f, 1e-6f);
    }
}

TEST(GltfGeometry, ZeroNormalsAreRepaired) {
    TempDir dir;
    GltfWriter w = quadWriter(false);
    w.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
        w.floats({0, 0, 1, 0, 0, 0, 0, 0, 2, 0, 0, 1}, "VEC3");
    const Scene s = importOk(w.writeGlb(dir.path(), "zero"));
    for (const Vertex& v : s.meshes[0].vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
}

TEST(GltfGeometry, NonIndexedTriangles) {
    TempDir dir;
    GltfWriter w;
    const int pos = w.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    w.mesh(json{{"POSITION", pos}});
    w.scene({w.node(json{{"mesh", 0}})});
    const Scene s = importOk(w.writeGlb(dir.path(), "noidx"));
    EXPECT_EQ(s.meshes[0].triangle_count(), 2u);
}

TEST(GltfGeometry, IndexCountNotMultipleOfThreeWarns) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["accessors"][3]["count"] = 5;
    const Scene s = importOk(w.writeGlb(dir.path(), "five"));
    EXPECT_EQ(s.meshes[0].triangle_count(), 1u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("meshes[0].primitives[0]"), std::string::npos);
}

TEST(GltfGeometry, QuantizedInterleavedAttributes) {
    TempDir dir;
    GltfWriter w;
    // One interleaved view: position float3 (12) | normal byte4 normalized (4) | uv ushort2
    // normalized (4) | colour ubyte4 normalized (4) = 24 bytes per vertex.
    struct V {
        float p[3];
        std::int8_t n[4];
        std::uint16_t uv[2];
        std::uint8_t c[4];
    };
    static_assert(sizeof(V) == 24);
    std::vector<V> verts{{{0, 0, 0}, {0, 0, 127, 0}, {0, 65535}, {255, 0, 0, 255}},
                         {{1, 0, 0}, {0, 0, 127, 0}, {65535, 65535}, {0, 255, 0, 128}},
                         {{0, 1, 0}, {0, -128, 127, 0}, {0, 0}, {0, 0, 255, 0}}};
    const int view = w.view(verts, sizeof(V));
    const int pos = w.accessor(view, 5126, 3, "VEC3");
    const int nrm = w.accessor(view, 5120, 3, "VEC3", true, 12);
    const int uv = w.accessor(view, 5123, 3, "VEC2", true, 16);
    const int col = w.accessor(view, 5121, 3, "VEC4", true, 20);
    w.mesh(json{{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}, {"COLOR_0", col}});
    w.scene({w.node(json{{"mesh", 0}})});
    const Scene s = importOk(w.writeGlb(dir.path(), "quant"));
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.vertices.size(), 3u);
    EXPECT_TRUE(m.has_vertex_colors);
    EXPECT_EQ(m.vertices[1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(m.vertices[1].uv0, glm::vec2(1, 1));
    EXPECT_NEAR(m.vertices[1].color.a, 128.0f / 255.0f, 1e-6f);
    EXPECT_EQ(m.vertices[2].color, glm::vec4(0, 0, 1, 0));
    // byte -128 normalizes to -1 (clamped), then the normal is renormalised.
    EXPECT_NEAR(m.vertices[2].normal.y, -std::sqrt(0.5f), 1e-5f);
    EXPECT_NEAR(m.vertices[0].normal.z, 1.0f, 1e-6f);
}

TEST(GltfGeometry, Color0Vec3AndFloat) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] =
        w.floats({0.5f, 0.25f, 1, 1, 1, 1, 0, 0, 0, 1, 0, 0}, "VEC3");
    const Scene s = importOk(w.writeGlb(dir.path(), "rgb"));
    EXPECT_TRUE(s.meshes[0].has_vertex_colors);
    EXPECT_EQ(s.meshes[0].vertices[0].color, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
}

TEST(GltfGeometry, SparseAccessorWithoutBufferView) {
    TempDir dir;
    GltfWriter w = quadWriter();
    const int idx = w.view(std::vector<std::uint8_t>{2, 0, 0, 0});
    const int val = w.view(std::vector<float>{5, 6, 7});
    w.doc["accessors"][0].erase("bufferView");
    w.doc["accessors"][0].erase("byteOffset");
    w.doc["accessors"][0]["sparse"] =
        json{{"count", 1},
             {"indices", {{"bufferView", idx}, {"componentType", 5121}}},
             {"values", {{"bufferView", val}}}};
    const Scene s = importOk(w.writeGlb(dir.path(), "sparse0"));
    EXPECT_EQ(s.meshes[0].vertices[0].position, glm::vec3(0));
    EXPECT_EQ(s.meshes[0].vertices[2].position, glm::vec3(5, 6, 7));
}

TEST(GltfGeometry, TransformsComposeParentFirst) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["nodes"][0]["translation"] = {1, 2, 3};
    w.doc["nodes"][0]["rotation"] = {0, std::sin(std::numbers::pi / 4), 0,
                                     std::cos(std::numbers::pi / 4)};
    w.doc["nodes"][0]["scale"] = {2, 2, 2};
    const int parent = w.node(json{{"translation", {10, 0, 0}}, {"children", {0}}});
    w.scene({parent});
    GltfImportOptions options;
    options.parent_transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 100, 0));
    const Scene s = importOk(w.writeGlb(dir.path(), "trs"), options);
    ASSERT_EQ(s.instances.size(), 1u);
    const glm::dmat4 expected =
        glm::translate(glm::dmat4(1.0), glm::dvec3(10, 100, 0)) *
        glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
        glm::rotate(glm::dmat4(1.0), std::numbers::pi / 2, glm::dvec3(0, 1, 0)) *
        glm::scale(glm::dmat4(1.0), glm::dvec3(2));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(s.instances[0].transform[c][r], expected[c][r], 1e-12);
}

TEST(GltfGeometry, SharedMeshesAreInstancedAndObjectsNumberedPerNode) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["meshes"][0]["primitives"].push_back(w.doc["meshes"][0]["primitives"][0]);
    w.node(json{{"mesh", 0}, {"translation", {2, 0, 0}}});
    w.scene({0, 1});
    Scene s;
    s.instances.push_back(Instance{.object = 4});
    s.meshes.push_back(Mesh{});
    ASSERT_TRUE(appendGltf(s, w.writeGlb(dir.path(), "shared"), {}));
    ASSERT_EQ(s.instances.size(), 5u);  // the existing one + 2 nodes x 2 primitives
    EXPECT_EQ(s.meshes.size(), 3u);     // the existing one + 2 primitives
    EXPECT_EQ(s.instances[1].object, 5);
    EXPECT_EQ(s.instances[2].object, 5);  // same node, same object
    EXPECT_EQ(s.instances[3].object, 6);
    EXPECT_EQ(s.instances[1].mesh, s.instances[3].mesh);
}

TEST(GltfGeometry, ComputedTangentsFollowUVs) {
    TempDir dir;
    GltfWriter w = quadWriter();
    // uv (0,1) at the origin, u along +x, v decreasing along +y: tangent +x, bitangent
    // (up the image) +y = cross(+z, +x), so w = +1.
    writeFile(dir / "n.png", pngBytes(1, 1, 4, {128, 128, 255, 255}));
    w.doc["images"] = json::array({json{{"uri", "n.png"}}});
    w.doc["textures"] = json::array({json{{"source", 0}}});
    w.doc["materials"] = json::array({json{{"normalTexture", {{"index", 0}, {"scale", 0.5}}}}});
    w.doc["meshes"][0]["primitives"][0]["material"] = 0;
    const Scene q = importOk(w.writeGltf(dir.path(), "tangent"));
    const Mesh& m = q.meshes[0];
    EXPECT_TRUE(m.has_tangents);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(v.tangent.x, 1.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
    const Material& mat = q.materials[static_cast<std::size_t>(m.material)];
    EXPECT_TRUE(mat.normal_texture.valid());
    EXPECT_DOUBLE_EQ(mat.normal_scale, 0.5);
    EXPECT_FALSE(q.textures[static_cast<std::size_t>(mat.normal_texture.texture)].srgb);
}

TEST(GltfGeometry, ComputedTangentsAgreeWithStoredOnes) {
    GBR_REQUIRE_SAMPLES();
    // AlphaBlendModeTest stores tangents from a MikkTSpace pipeline on v-up UVs (Blender's),
    // the convention glTF's "+Y is up" normal maps need: ours, computed from the same UVs, must
    // match them in direction and handedness. (TwoSidedPlane is no reference: its mirrored UV
    // layout stores w = +1 where that convention gives -1.)
    Scene s;
    ASSERT_TRUE(appendGltf(s, sample("AlphaBlendModeTest", "AlphaBlendModeTest.glb"), {}));
    std::size_t agree = 0, total = 0;
    for (const Mesh& stored : s.meshes) {
        ASSERT_TRUE(stored.has_tangents);
        Mesh computed = stored;
        gltf::computeTangents(computed, 0);
        for (std::size_t i = 0; i < stored.vertices.size(); ++i) {
            const glm::vec4 a = stored.vertices[i].tangent, b = computed.vertices[i].tangent;
            agree += glm::dot(glm::vec3(a), glm::vec3(b)) > 0.9f && a.w == b.w;
            ++total;
        }
    }
    EXPECT_GT(total, 100u);
    EXPECT_EQ(agree, total);
}

}  // namespace
}  // namespace gbr::test
