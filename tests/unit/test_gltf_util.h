// Shared by the test_gltf_*.cpp files: sample paths, temp dirs, a small glTF writer and the
// invariants every imported scene must satisfy.
#pragma once

#include "scene/gltf_loader.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace gbr::test {

namespace fs = std::filesystem;
using nlohmann::json;

inline fs::path samplesDir() { return fs::path(GBR_GLTF_SAMPLES); }
inline fs::path sample(const std::string& model, const std::string& file) {
    return samplesDir() / model / file;
}

// Skips (not passes) a test when the Khronos samples are not beside the checkout.
#define GBR_REQUIRE_SAMPLES()                                                                \
    do {                                                                                     \
        if (!std::filesystem::is_directory(gbr::test::samplesDir()))                         \
            GTEST_SKIP() << "glTF sample models not found at " << gbr::test::samplesDir()    \
                         << "; these tests need ../shared/gltf-samples beside the checkout"; \
    } while (0)

// A fresh directory under the system temp folder, removed with everything in it.
class TempDir {
public:
    TempDir() {
        static std::atomic<int> counter{0};
        std::random_device rd;
        path_ = fs::temp_directory_path() /
                ("gbr-gltf-test-" + std::to_string(rd()) + "-" + std::to_string(counter++));
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& name) const { return path_ / name; }

private:
    fs::path path_;
};

inline void writeFile(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// PNG bytes of a w x h image with `channels` 8-bit channels.
inline std::string pngBytes(int w, int h, int channels, const std::vector<std::uint8_t>& pixels) {
    std::string out;
    stbi_write_png_to_func(
        [](void* ctx, void* data, int size) {
            static_cast<std::string*>(ctx)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
        },
        &out, w, h, channels, pixels.data(), w * channels);
    return out;
}

// Builds glTF files: binary data goes into one buffer, the JSON is an nlohmann object.
struct GltfWriter {
    json doc = json{{"asset", {{"version", "2.0"}}}};
    std::string bin;

    template <class T>
    int view(const std::vector<T>& data, int stride = 0) {
        while (bin.size() % 4) bin.push_back('\0');
        const std::size_t offset = bin.size();
        bin.append(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(T));
        json v{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(T)}};
        if (stride) v["byteStride"] = stride;
        doc["bufferViews"].push_back(v);
        return static_cast<int>(doc["bufferViews"].size()) - 1;
    }
    int accessor(int view, int component_type, std::size_t count, const std::string& type,
                 bool normalized = false, std::size_t offset = 0) {
        json a{{"bufferView", view},
               {"componentType", component_type},
               {"count", count},
               {"type", type},
               {"byteOffset", offset}};
        if (normalized) a["normalized"] = true;
        doc["accessors"].push_back(a);
        return static_cast<int>(doc["accessors"].size()) - 1;
    }
    int floats(const std::vector<float>& data, const std::string& type) {
        const std::size_t n = type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 1;
        return accessor(view(data), 5126, data.size() / n, type);
    }
    int indices(const std::vector<std::uint16_t>& data) {
        return accessor(view(data), 5123, data.size(), "SCALAR");
    }
    // One node per mesh, all roots of scene 0.
    int mesh(json attributes, int indices = -1, int material = -1, int mode = 4) {
        json prim{{"attributes", attributes}, {"mode", mode}};
        if (indices >= 0) prim["indices"] = indices;
        if (material >= 0) prim["material"] = material;
        doc["meshes"].push_back(json{{"primitives", json::array({prim})}});
        return static_cast<int>(doc["meshes"].size()) - 1;
    }
    int node(json n) {
        doc["nodes"].push_back(n);
        const int index = static_cast<int>(doc["nodes"].size()) - 1;
        return index;
    }
    void scene(std::vector<int> roots) {
        doc["scenes"] = json::array({json{{"nodes", roots}}});
        doc["scene"] = 0;
    }
    void finishBuffer(const std::string& uri = "") {
        while (bin.size() % 4) bin.push_back('\0');
        json b{{"byteLength", bin.size()}};
        if (!uri.empty()) b["uri"] = uri;
        doc["buffers"] = json::array({b});
    }

    // .gltf with the buffer in NAME.bin beside it.
    fs::path writeGltf(const fs::path& dir, const std::string& name) {
        finishBuffer(name + ".bin");
        writeFile(dir / (name + ".bin"), bin);
        writeFile(dir / (name + ".gltf"), doc.dump(1));
        return dir / (name + ".gltf");
    }
    std::string glb() {
        if (!bin.empty()) finishBuffer();
        std::string text = doc.dump();
        while (text.size() % 4) text.push_back(' ');
        std::string out = "glTF";
        const auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
        u32(2);
        u32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
        u32(static_cast<std::uint32_t>(text.size()));
        u32(0x4E4F534A);
        out += text;
        if (bin.empty()) {  // no BIN chunk at all: the GLB spec omits an empty one
            const auto length = static_cast<std::uint32_t>(out.size());
            std::memcpy(out.data() + 8, &length, 4);
            return out;
        }
        u32(static_cast<std::uint32_t>(bin.size()));
        u32(0x004E4942);
        out += bin;
        return out;
    }
    fs::path writeGlb(const fs::path& dir, const std::string& name) {
        const std::string bytes = glb();
        writeFile(dir / (name + ".glb"), bytes);
        return dir / (name + ".glb");
    }
};

// A unit quad in the XY plane facing +Z (two triangles), positions/normals/uvs, indexed.
inline GltfWriter quadWriter(bool with_normals = true) {
    GltfWriter w;
    const int pos = w.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    const int uv = w.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
    json attributes{{"POSITION", pos}, {"TEXCOORD_0", uv}};
    if (with_normals) attributes["NORMAL"] = w.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const int idx = w.indices({0, 1, 2, 0, 2, 3});
    w.mesh(attributes, idx);
    w.scene({w.node(json{{"mesh", 0}})});
    return w;
}

inline Result<Scene> importFile(const fs::path& file, bool as_scene = true) {
    Scene scene;
    GltfImportOptions options;
    options.as_scene = as_scene;
    if (auto r = appendGltf(scene, file, options); !r) return std::unexpected(r.error());
    return scene;
}

// What every imported scene must satisfy, whatever the file.
inline void expectValidScene(const Scene& s, const std::string& label) {
    SCOPED_TRACE(label);
    ASSERT_FALSE(s.materials.empty());
    ASSERT_FALSE(s.meshes.empty());
    ASSERT_FALSE(s.instances.empty());
    for (const Mesh& m : s.meshes) {
        SCOPED_TRACE(m.name);
        EXPECT_FALSE(m.vertices.empty());
        EXPECT_GT(m.triangle_count(), 0u);
        EXPECT_EQ(m.indices.size() % 3, 0u);
        EXPECT_TRUE(m.material >= 0 && static_cast<std::size_t>(m.material) < s.materials.size());
        std::size_t bad_index = 0, bad_normal = 0, bad_value = 0, bad_tangent = 0;
        for (std::uint32_t i : m.indices) bad_index += i >= m.vertices.size();
        for (const Vertex& v : m.vertices) {
            bad_normal += std::abs(glm::length(v.normal) - 1.0f) > 1e-3f;
            for (int c = 0; c < 3; ++c)
                bad_value += !std::isfinite(v.position[c]) || !std::isfinite(v.normal[c]);
            if (m.has_tangents)
                bad_tangent += std::abs(glm::length(glm::vec3(v.tangent)) - 1.0f) > 1e-3f ||
                               std::abs(std::abs(v.tangent.w) - 1.0f) > 0.0f;
        }
        EXPECT_EQ(bad_index, 0u) << "indices out of range";
        EXPECT_EQ(bad_normal, 0u) << "normals not unit length";
        EXPECT_EQ(bad_value, 0u) << "NaN or Inf in positions or normals";
        EXPECT_EQ(bad_tangent, 0u) << "tangents not unit or handedness not +-1";
    }
    for (const Instance& inst : s.instances)
        EXPECT_TRUE(inst.mesh >= 0 && static_cast<std::size_t>(inst.mesh) < s.meshes.size());
    for (const Material& mat : s.materials) {
        SCOPED_TRACE(mat.name);
        EXPECT_LE(mat.k_ambient + mat.k_diffuse + mat.k_specular, 1.0 + 1e-6);
        EXPECT_GE(mat.k_diffuse, 0.0);
        EXPECT_GE(mat.k_specular, 0.0);
        EXPECT_GE(mat.shininess, 0.0);
        for (const TextureRef* t : {&mat.base_texture, &mat.normal_texture, &mat.emissive_texture})
            if (t->valid()) {
                ASSERT_LT(static_cast<std::size_t>(t->texture), s.textures.size());
                const Texture& tex = s.textures[static_cast<std::size_t>(t->texture)];
                EXPECT_EQ(tex.rgba8.size(), std::size_t(tex.width) * tex.height * 4);
                EXPECT_GT(tex.width, 0);
            }
    }
}

}  // namespace gbr::test
