#include "fuzz_inputs.h"

#include "image/image.h"
#include "image/signatures.h"
#include "scene/gltf_file_set.h"
#include "scene/scene_loader.h"
#include "scene/texture_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>

namespace gbr::fuzz {
namespace {

using Violation = std::optional<std::string>;

Violation checkRefusal(const Error& error, const std::string& name) {
    const std::string& m = error.message;
    if (error.code != ExitCode::BadInput && error.code != ExitCode::Runtime)
        return "exit code " + std::to_string(int(error.code)) + " for a bad input: " + m;
    // Scene validation reports every problem, one per line (gbr prints each with its own
    // "gbr: error: " prefix): each line names the file, and none is empty or holds a control
    // character a file smuggled in (quoted text passes through printable()).
    std::size_t start = 0;
    do {
        const std::size_t end = std::min(m.find('\n', start), m.size());
        const std::string_view line(m.data() + start, end - start);
        if (!line.starts_with(name + ": ")) return "a message line does not start with '" + name + ": ': " + m;
        for (const char c : line)
            if (static_cast<unsigned char>(c) < 0x20) return "a message line holds a control character: " + m;
        start = end + 1;
    } while (start < m.size());
    return std::nullopt;
}

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool validTexture(const TextureRef& ref, const Scene& s) {
    return ref.texture >= -1 && ref.texture < int(s.textures.size());
}

bool validMaterial(int material, const Scene& s) {
    return material >= -1 && material < int(s.materials.size());
}

Violation checkImageSide(int side, const char* what) {
    if (side < 1 || side > kMaxImageSide)
        return std::string(what) + " " + std::to_string(side) + " outside 1.." +
               std::to_string(kMaxImageSide);
    return std::nullopt;
}

// What every consumer of a loaded Scene (renderer, reference, dump) relies on.
Violation checkScene(const Scene& s) {
    if (auto v = checkImageSide(s.image.width, "image width")) return v;
    if (auto v = checkImageSide(s.image.height, "image height")) return v;
    if (s.materials.empty()) return "no default material";
    if (s.lights.size() > kMaxLights)
        return std::to_string(s.lights.size()) + " lights, above the limit";
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const Light& l = s.lights[i];
        if (!finite(l.position) || !finite(l.direction) || !finite(l.intensity) ||
            !finite(l.attenuation))
            return "lights[" + std::to_string(i) + "] has a non-finite value";
        if (l.intensity.x < 0 || l.intensity.y < 0 || l.intensity.z < 0)
            return "lights[" + std::to_string(i) + "] has a negative intensity";
        if (l.type != LightType::Point && std::abs(glm::length(l.direction) - 1.0) > 1e-6)
            return "lights[" + std::to_string(i) + "] direction is not unit length";
    }
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const Material& m = s.materials[i];
        if (!validTexture(m.base_texture, s) || !validTexture(m.normal_texture, s) ||
            !validTexture(m.emissive_texture, s))
            return "materials[" + std::to_string(i) + "] names a texture that does not exist";
        if (!std::isfinite(m.k_ambient) || !std::isfinite(m.k_diffuse) ||
            !std::isfinite(m.k_specular) || !std::isfinite(m.shininess) || !finite(m.color) ||
            !finite(m.emission) || !std::isfinite(m.opacity))
            return "materials[" + std::to_string(i) + "] has a non-finite value";
    }
    for (std::size_t i = 0; i < s.textures.size(); ++i) {
        const Texture& t = s.textures[i];
        if (auto v = checkImageSide(t.width, "texture width")) return v;
        if (auto v = checkImageSide(t.height, "texture height")) return v;
        if (t.rgba8.size() != std::size_t(t.width) * std::size_t(t.height) * 4)
            return "textures[" + std::to_string(i) + "] byte count does not match its size";
    }
    for (std::size_t i = 0; i < s.meshes.size(); ++i) {
        const Mesh& m = s.meshes[i];
        const std::string name = "meshes[" + std::to_string(i) + "]";
        if (!validMaterial(m.material, s)) return name + " names a material that does not exist";
        if (m.indices.empty() || m.indices.size() % 3 != 0)
            return name + " has " + std::to_string(m.indices.size()) + " indices";
        for (std::uint32_t index : m.indices)
            if (index >= m.vertices.size()) return name + " has an index out of range";
        for (const Vertex& v : m.vertices)
            if (!finite(v.position) || !finite(v.normal))
                return name + " has a non-finite position or normal";
    }
    for (std::size_t i = 0; i < s.instances.size(); ++i) {
        const Instance& inst = s.instances[i];
        const std::string name = "instances[" + std::to_string(i) + "]";
        if (inst.mesh < 0 || inst.mesh >= int(s.meshes.size()))
            return name + " names a mesh that does not exist";
        if (!validMaterial(inst.material_override, s))
            return name + " names a material that does not exist";
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(inst.transform[c][r])) return name + " transform is not finite";
    }
    return std::nullopt;
}

Violation checkLoaded(const Result<Scene>& scene, const std::string& name) {
    return scene ? checkScene(*scene) : checkRefusal(scene.error(), name);
}

Violation checkImage(const Result<ImageRGBA>& image, const std::string& name) {
    if (!image) return checkRefusal(image.error(), name);
    if (auto v = checkImageSide(image->width, "image width")) return v;
    if (auto v = checkImageSide(image->height, "image height")) return v;
    if (image->pixels.size() != std::size_t(image->width) * std::size_t(image->height) * 4)
        return "image float count does not match its size";
    return std::nullopt;
}

// Splits a bundle (see kBundleFileMarker) into the main file and the named files.
std::string_view splitBundle(std::string_view bytes, gltf::MemoryFileSet& files) {
    std::size_t at = bytes.find(kBundleFileMarker);
    const std::string_view main = bytes.substr(0, at);
    while (at != std::string_view::npos) {
        const std::size_t name_start = at + kBundleFileMarker.size();
        const std::size_t name_end = bytes.find('\n', name_start);
        if (name_end == std::string_view::npos) break;
        const std::size_t next = bytes.find(kBundleFileMarker, name_end + 1);
        const std::size_t end = next == std::string_view::npos ? bytes.size() : next;
        files.add(std::string(bytes.substr(name_start, name_end - name_start)),
                  std::string(bytes.substr(name_end + 1, end - name_end - 1)));
        at = next;
    }
    return main;
}

}  // namespace

std::optional<std::string> sceneJsonInput(std::string_view bytes) {
    // Relative mesh and texture paths resolve into a folder that does not exist: this target
    // is about the parser and validator (glTF and images have targets of their own).
    const std::string name = "fuzz.json";
    return checkLoaded(parseSceneJson(bytes, name, "/nonexistent/gbr-fuzz", LoadOptions{}), name);
}

std::optional<std::string> gltfInput(std::string_view bytes) {
    gltf::MemoryFileSet files;
    const std::string_view main = splitBundle(bytes, files);
    const std::string name = "fuzz.gltf";
    return checkLoaded(loadGltfSceneFromMemory(main, name, files), name);
}

std::optional<std::string> glbInput(std::string_view bytes) {
    const std::string name = "fuzz.glb";
    return checkLoaded(loadGltfSceneFromMemory(bytes, name, gltf::MemoryFileSet{}), name);
}

std::optional<std::string> imageInput(std::string_view bytes) {
    const std::string name = "fuzz-image";
    // The reader of `gbr diff` (PNG, EXR) and, for EXR, its all-channels variant.
    if (auto v = checkImage(readImageFromMemory(bytes, name), name)) return v;
    if (image_signature::isExr(bytes)) {
        const auto channels = readExrChannelsFromMemory(bytes, name);
        if (!channels) {
            if (auto v = checkRefusal(channels.error(), name)) return v;
        } else {
            const std::size_t count = std::size_t(channels->width) * std::size_t(channels->height);
            for (const ImageChannel& c : channels->channels)
                if (c.values.size() != count) return "channel " + c.name + " has the wrong size";
        }
    }
    // The texture decoder of scene files and glTF (PNG, JPEG and what else stb reads).
    const auto texture =
        decodeTextureMemory(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                            name, /*srgb=*/true);
    if (!texture) return checkRefusal(texture.error(), name);
    if (auto v = checkImageSide(texture->width, "texture width")) return v;
    if (auto v = checkImageSide(texture->height, "texture height")) return v;
    if (texture->rgba8.size() != std::size_t(texture->width) * std::size_t(texture->height) * 4)
        return "texture byte count does not match its size";
    return std::nullopt;
}

std::optional<std::string> runInput(std::string_view kind, std::string_view bytes) {
    if (kind == "scene_json") return sceneJsonInput(bytes);
    if (kind == "gltf") return gltfInput(bytes);
    if (kind == "glb") return glbInput(bytes);
    if (kind == "image") return imageInput(bytes);
    return "unknown input kind '" + std::string(kind) + "'";
}

}  // namespace gbr::fuzz
