// Material, texture and light mapping: the metallic-roughness -> Phong rule of docs/gltf.md,
// alpha modes, samplers, KHR_texture_transform and KHR_lights_punctual, on files written here.
#include "test_gltf_util.h"

#include "scene/gltf_materials.h"

#include <numbers>

namespace gbr::test {
namespace {

TEST(GltfPhongRule, ConservesEnergyEverywhere) {
    for (double m = 0.0; m <= 1.0 + 1e-9; m += 0.05)
        for (double r = 0.0; r <= 1.0 + 1e-9; r += 0.05)
            for (const glm::dvec3 base : {glm::dvec3(0.0), glm::dvec3(1.0),
                                          glm::dvec3(1.0, 0.8, 0.3), glm::dvec3(0.02, 0.5, 0.0)}) {
                const auto t = gltf::phongFromMetallicRoughness(base, m, r);
                SCOPED_TRACE(testing::Message() << "m " << m << " r " << r);
                EXPECT_LE(t.k_ambient + t.k_diffuse + t.k_specular, 1.0 + 1e-12);
                EXPECT_GE(t.k_diffuse, 0.0);
                EXPECT_GE(t.k_specular, 0.0);
                EXPECT_GE(t.shininess, 1.0);
                EXPECT_LE(t.shininess, 1024.0);
                for (int c = 0; c < 3; ++c) {
                    EXPECT_GE(t.specular_color[c], 0.0);
                    EXPECT_LE(t.specular_color[c], 1.0);
                }
            }
    // Out-of-range inputs are clamped, never amplified.
    const auto wild = gltf::phongFromMetallicRoughness(glm::dvec3(5.0), 3.0, -2.0);
    EXPECT_LE(wild.k_ambient + wild.k_diffuse + wild.k_specular, 1.0 + 1e-12);
}

TEST(GltfPhongRule, SpecularGrowsWithMetallicAndShrinksWithRoughness) {
    const glm::dvec3 white(1.0);
    for (double r = 0.0; r <= 1.0; r += 0.1)
        for (double m = 0.0; m + 0.1 <= 1.0; m += 0.1) {
            EXPECT_LE(gltf::phongFromMetallicRoughness(white, m, r).k_specular,
                      gltf::phongFromMetallicRoughness(white, m + 0.1, r).k_specular + 1e-12);
            EXPECT_GE(gltf::phongFromMetallicRoughness(white, m, r).k_diffuse + 1e-12,
                      gltf::phongFromMetallicRoughness(white, m + 0.1, r).k_diffuse);
        }
    for (double m = 0.0; m <= 1.0; m += 0.25)
        for (double r = 0.0; r + 0.1 <= 1.0; r += 0.1) {
            const auto a = gltf::phongFromMetallicRoughness(white, m, r);
            const auto b = gltf::phongFromMetallicRoughness(white, m, r + 0.1);
            EXPECT_GE(a.k_specular + 1e-12, b.k_specular);
            EXPECT_GE(a.shininess, b.shininess);
        }
}

TEST(GltfPhongRule, KnownPoints) {
    // Values worked out by hand from the formulas in docs/gltf.md.
    const auto plastic = gltf::phongFromMetallicRoughness(glm::dvec3(0.5), 0.0, 0.5);
    EXPECT_DOUBLE_EQ(plastic.shininess, 7.5);  // (2/0.25^2 - 2) / 4
    EXPECT_NEAR(plastic.k_specular, 0.04 * 9.5 / 2.0, 1e-12);
    EXPECT_NEAR(plastic.k_diffuse, 0.9 - 0.19, 1e-12);
    EXPECT_EQ(plastic.specular_color, glm::dvec3(1.0));  // dielectric highlights are white
    const auto gold = gltf::phongFromMetallicRoughness(glm::dvec3(1.0, 0.8, 0.4), 1.0, 0.2);
    EXPECT_DOUBLE_EQ(gold.k_diffuse, 0.0);
    EXPECT_DOUBLE_EQ(gold.k_specular, 0.9);
    EXPECT_DOUBLE_EQ(gold.shininess, 312.0);  // (2/0.04^2 - 2) / 4
    EXPECT_NEAR(gold.specular_color.g, 0.8, 1e-12);
    EXPECT_NEAR(gold.specular_color.b, 0.4, 1e-12);
    const auto mirror = gltf::phongFromMetallicRoughness(glm::dvec3(1.0), 1.0, 0.0);
    EXPECT_DOUBLE_EQ(mirror.shininess, 1024.0);
}

// A quad whose primitive uses materials[0] = `material` (plus optional images/textures).
GltfWriter quadWith(json material) {
    GltfWriter w = quadWriter();
    w.doc["materials"] = json::array({material});
    w.doc["meshes"][0]["primitives"][0]["material"] = 0;
    return w;
}

const Material& materialOf(const Scene& s) {
    return s.materials[static_cast<std::size_t>(s.meshes.at(0).material)];
}

TEST(GltfMaterials, FactorsAlphaModesAndFlags) {
    TempDir dir;
    {
        const Scene s = *importFile(
            quadWith(json{{"pbrMetallicRoughness",
                           {{"baseColorFactor", {0.2, 0.4, 0.6, 0.3}}, {"metallicFactor", 0.0}}},
                          {"alphaMode", "BLEND"},
                          {"doubleSided", true},
                          {"emissiveFactor", {1.0, 0.5, 0.0}},
                          {"extensions",
                           {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}})
                .writeGlb(dir.path(), "blend"));
        const Material& m = materialOf(s);
        EXPECT_EQ(m.color, glm::dvec3(0.2, 0.4, 0.6));
        EXPECT_EQ(m.alpha_mode, AlphaMode::Blend);
        EXPECT_DOUBLE_EQ(m.opacity, 0.3);
        EXPECT_TRUE(m.transparent());
        EXPECT_TRUE(m.double_sided);
        EXPECT_EQ(m.emission, glm::dvec3(4.0, 2.0, 0.0));
    }
    {
        const Scene s = *importFile(
            quadWith(json{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.5}}}},
                          {"alphaMode", "MASK"},
                          {"alphaCutoff", 0.25}})
                .writeGlb(dir.path(), "mask"));
        const Material& m = materialOf(s);
        EXPECT_EQ(m.alpha_mode, AlphaMode::Mask);
        EXPECT_DOUBLE_EQ(m.opacity, 1.0);       // masked surfaces stay in the opaque passes
        EXPECT_DOUBLE_EQ(m.alpha_cutoff, 0.5);  // 0.5 * texture alpha >= 0.25
        EXPECT_FALSE(m.transparent());
    }
    {
        const Scene s = *importFile(
            quadWith(json{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.1}}}}})
                .writeGlb(dir.path(), "opaque"));
        EXPECT_DOUBLE_EQ(materialOf(s).opacity, 1.0);  // OPAQUE ignores alpha
        EXPECT_FALSE(materialOf(s).double_sided);
        EXPECT_DOUBLE_EQ(materialOf(s).metallic, 1.0);  // glTF defaults
        EXPECT_DOUBLE_EQ(materialOf(s).roughness, 1.0);
    }
}

TEST(GltfMaterials, PrimitiveWithoutMaterialUsesTheDefault) {
    TempDir dir;
    Scene s;
    s.materials.push_back(Material{.name = "scene default"});
    ASSERT_TRUE(appendGltf(s, quadWriter().writeGlb(dir.path(), "nomat"), {}));
    EXPECT_EQ(s.meshes[0].material, 0);
    EXPECT_EQ(s.materials.size(), 1u);
}

TEST(GltfMaterials, BadAlphaModeIsAnError) {
    TempDir dir;
    auto r = importFile(quadWith(json{{"alphaMode", "CLIP"}}).writeGlb(dir.path(), "alpha"));
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("materials[0].alphaMode"), std::string::npos);
}

TEST(GltfTextures, SamplerTransformAndGreyscaleExpansion) {
    TempDir dir;
    writeFile(dir / "grey.png", pngBytes(2, 1, 1, {10, 200}));
    GltfWriter w = quadWith(json{{"pbrMetallicRoughness",
                                  {{"baseColorTexture",
                                    {{"index", 0},
                                     {"extensions",
                                      {{"KHR_texture_transform",
                                        {{"offset", {0.5, 0.25}},
                                         {"rotation", std::numbers::pi / 2},
                                         {"scale", {2.0, 3.0}},
                                         {"texCoord", 1}}}}}}}}}});
    w.doc["images"] = json::array({json{{"uri", "grey.png"}}});
    w.doc["samplers"] = json::array(
        {json{{"magFilter", 9728}, {"minFilter", 9986}, {"wrapS", 33071}, {"wrapT", 33648}}});
    w.doc["textures"] = json::array({json{{"source", 0}, {"sampler", 0}}});
    w.doc["extensionsUsed"] = json::array({"KHR_texture_transform"});
    auto s = importFile(w.writeGltf(dir.path(), "tex"));
    ASSERT_TRUE(s) << s.error().message;
    const Material& m = materialOf(*s);
    ASSERT_TRUE(m.base_texture.valid());
    const Texture& t = s->textures[static_cast<std::size_t>(m.base_texture.texture)];
    EXPECT_EQ(t.width, 2);
    EXPECT_EQ(t.rgba8, (std::vector<std::uint8_t>{10, 10, 10, 255, 200, 200, 200, 255}));
    EXPECT_TRUE(t.srgb);
    EXPECT_EQ(t.sampler.mag_filter, 0x2600);
    EXPECT_EQ(t.sampler.min_filter, 0x2702);
    EXPECT_EQ(t.sampler.wrap_s, 0x812F);
    EXPECT_EQ(t.sampler.wrap_t, 0x8370);
    EXPECT_EQ(m.base_texture.texcoord, 1);
    // glTF's definition: uv' = T * R * S * uv with R = [[c, s], [-s, c]] (row notation).
    const glm::dvec2 uv(0.3, 0.7);
    const double c = std::cos(std::numbers::pi / 2), sn = std::sin(std::numbers::pi / 2);
    const glm::dvec2 scaled(2.0 * uv.x, 3.0 * uv.y);
    const glm::dvec2 expected(c * scaled.x + sn * scaled.y + 0.5,
                              -sn * scaled.x + c * scaled.y + 0.25);
    const glm::dvec3 got = m.base_texture.uv_transform() * glm::dvec3(uv, 1.0);
    EXPECT_NEAR(got.x, expected.x, 1e-12);
    EXPECT_NEAR(got.y, expected.y, 1e-12);
    EXPECT_TRUE(s->warnings.empty());
}

TEST(GltfTextures, DefaultSamplerAndSharedTextures) {
    TempDir dir;
    writeFile(dir / "c.png", pngBytes(1, 1, 3, {255, 0, 0}));
    GltfWriter w = quadWith(json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                                 {"emissiveTexture", {{"index", 0}}},
                                 {"normalTexture", {{"index", 0}}}});
    w.doc["images"] = json::array({json{{"uri", "c.png"}}});
    w.doc["textures"] = json::array({json{{"source", 0}}});
    auto s = importFile(w.writeGltf(dir.path(), "shared"));
    ASSERT_TRUE(s) << s.error().message;
    const Material& m = materialOf(*s);
    EXPECT_EQ(m.base_texture.texture, m.emissive_texture.texture);  // both sRGB: one copy
    EXPECT_NE(m.base_texture.texture, m.normal_texture.texture);    // linear: its own copy
    EXPECT_EQ(s->textures.size(), 2u);
    const Texture& t = s->textures[0];
    EXPECT_EQ(t.sampler.mag_filter, Sampler{}.mag_filter);
    EXPECT_EQ(t.sampler.wrap_s, 0x2901);
    EXPECT_EQ(t.rgba8, (std::vector<std::uint8_t>{255, 0, 0, 255}));
}

TEST(GltfTextures, MetallicRoughnessTextureIsKeptAndItsMeanMakesTheMaterialTerms) {
    TempDir dir;
    // G (roughness) averages 0.5, B (metallic) averages 0.25 over the four pixels.
    writeFile(dir / "mr.png", pngBytes(2, 2, 3, {0, 0, 0, 0, 255, 255, 0, 255, 0, 0, 0, 0}));
    GltfWriter w = quadWith(json{{"pbrMetallicRoughness",
                                  {{"metallicFactor", 0.8},
                                   {"roughnessFactor", 0.6},
                                   {"metallicRoughnessTexture", {{"index", 0}}}}}});
    w.doc["images"] = json::array({json{{"uri", "mr.png"}}});
    w.doc["textures"] = json::array({json{{"source", 0}}});
    auto s = importFile(w.writeGltf(dir.path(), "mr"));
    ASSERT_TRUE(s) << s.error().message;
    const Material& m = materialOf(*s);
    EXPECT_DOUBLE_EQ(m.metallic, 0.8) << "the factor: renderers multiply the texture in per pixel";
    EXPECT_DOUBLE_EQ(m.roughness, 0.6);
    // The material's own terms stand for its mean texel.
    const auto expected = gltf::phongFromMetallicRoughness(m.color, 0.8 * 0.25, 0.6 * 0.5);
    EXPECT_DOUBLE_EQ(m.k_specular, expected.k_specular);
    EXPECT_DOUBLE_EQ(m.shininess, expected.shininess);
    ASSERT_TRUE(m.metallic_roughness_texture.valid()) << "kept for per-pixel sampling";
    ASSERT_EQ(s->textures.size(), 1u);
    const Texture& t = s->textures[std::size_t(m.metallic_roughness_texture.texture)];
    EXPECT_FALSE(t.srgb) << "data, not colour";
    EXPECT_EQ(t.rgba8[4 * 1 + 1], 255) << "texel 1's roughness (G)";
    EXPECT_EQ(t.rgba8[4 * 1 + 2], 255) << "texel 1's metallic (B)";
}

TEST(GltfExtensions, UnsupportedUsedExtensionsWarnOnceEach) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["extensionsUsed"] =
        json::array({"KHR_materials_clearcoat", "KHR_lights_punctual", "EXT_foo"});
    auto s = importFile(w.writeGlb(dir.path(), "used"));
    ASSERT_TRUE(s) << s.error().message;
    ASSERT_EQ(s->warnings.size(), 2u);
    EXPECT_NE(s->warnings[0].find("KHR_materials_clearcoat"), std::string::npos);
    EXPECT_NE(s->warnings[1].find("EXT_foo"), std::string::npos);
    EXPECT_NE(s->warnings[0].find("used.glb: extensionsUsed"), std::string::npos);
}

TEST(GltfLights, PunctualLightsMapToGbrLights) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["extensionsUsed"] = json::array({"KHR_lights_punctual"});
    w.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({
        json{{"type", "directional"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 2.0}},
        json{{"type", "point"}, {"color", {0.0, 1.0, 0.0}}, {"intensity", 10.0}, {"range", 5.0}},
        json{
            {"type", "spot"},
            {"intensity", 3.0},
            {"spot",
             {{"innerConeAngle", std::numbers::pi / 8}, {"outerConeAngle", std::numbers::pi / 4}}}},
        json{{"type", "point"}},
    });
    const double h = std::sqrt(0.5);
    // Directional rotated -90 degrees about X: local -Z becomes world -Y.
    const int sun = w.node(json{{"rotation", {-h, 0, 0, h}},
                                {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    const int lamp = w.node(json{{"translation", {1, 2, 3}},
                                 {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    // The spot hangs under a translated parent and points along its default -Z.
    const int spot = w.node(json{{"translation", {0, 0, 1}},
                                 {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
    const int parent = w.node(json{{"translation", {0, 4, 0}}, {"children", {spot}}});
    const int plain = w.node(json{{"extensions", {{"KHR_lights_punctual", {{"light", 3}}}}}});
    w.scene({0, sun, lamp, parent, plain});
    auto s = importFile(w.writeGlb(dir.path(), "lights"), true);
    ASSERT_TRUE(s) << s.error().message;
    ASSERT_EQ(s->lights.size(), 4u);
    const Light& d = s->lights[0];
    EXPECT_EQ(d.type, LightType::Directional);
    EXPECT_EQ(d.intensity, glm::dvec3(2.0, 1.0, 0.5));
    EXPECT_NEAR(d.direction.y, -1.0, 1e-12);
    const Light& p = s->lights[1];
    EXPECT_EQ(p.type, LightType::Point);
    EXPECT_EQ(p.intensity, glm::dvec3(0.0, 10.0, 0.0));
    EXPECT_EQ(p.position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(p.attenuation, glm::dvec3(0, 0, 1));
    ASSERT_TRUE(p.range.has_value());
    EXPECT_DOUBLE_EQ(*p.range, 5.0);
    const Light& sp = s->lights[2];
    EXPECT_EQ(sp.type, LightType::Spot);
    EXPECT_EQ(sp.intensity, glm::dvec3(3.0));
    EXPECT_EQ(sp.position, glm::dvec3(0, 4, 1));
    EXPECT_NEAR(sp.direction.z, -1.0, 1e-12);
    EXPECT_NEAR(sp.cutoff_deg, 45.0, 1e-12);
    ASSERT_TRUE(sp.inner_deg.has_value());
    EXPECT_NEAR(*sp.inner_deg, 22.5, 1e-12);
    EXPECT_EQ(sp.attenuation, glm::dvec3(0, 0, 1));
    EXPECT_FALSE(sp.range.has_value());
    const Light& def = s->lights[3];  // glTF defaults: white, intensity 1, no range
    EXPECT_EQ(def.intensity, glm::dvec3(1.0));
    EXPECT_FALSE(def.range.has_value());
    EXPECT_EQ(s->ambient, glm::dvec3(0.0)) << "no default lighting when the file has lights";

    auto plain_import = importFile(dir / "lights.glb", false);
    ASSERT_TRUE(plain_import);
    EXPECT_TRUE(plain_import->lights.empty()) << "lights only with as_scene";
}

TEST(GltfCameras, OrthographicAndInfiniteFar) {
    TempDir dir;
    GltfWriter w = quadWriter();
    w.doc["cameras"] = json::array(
        {json{{"type", "orthographic"},
              {"orthographic", {{"xmag", 4.0}, {"ymag", 2.0}, {"znear", 0.0}, {"zfar", 50.0}}}},
         json{{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.5}}}}});
    // cameras[1] sits on an earlier node, cameras[0] on a later one: the first camera wins.
    w.node(json{{"camera", 1}});
    w.node(json{{"camera", 0}, {"translation", {0, 0, 5}}});
    w.scene({0, 1, 2});
    auto s = importFile(w.writeGlb(dir.path(), "ortho"), true);
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_EQ(s->camera.projection, Projection::Orthographic);
    EXPECT_DOUBLE_EQ(s->camera.ortho_half_height, 2.0);
    EXPECT_EQ(s->camera.position, glm::dvec3(0, 0, 5));
    EXPECT_EQ(s->image.width, 2 * s->image.height);  // xmag / ymag

    GltfWriter p = quadWriter();
    p.doc["cameras"] = json::array(
        {json{{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.5}}}}});
    p.node(json{{"camera", 0}});
    p.scene({0, 1});
    auto q = importFile(p.writeGlb(dir.path(), "persp"), true);
    ASSERT_TRUE(q) << q.error().message;
    EXPECT_TRUE(std::isinf(q->camera.far));
    EXPECT_NEAR(q->camera.fov_y_deg, 180.0 / std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace gbr::test
