#include "scene/gltf_extensions.h"

namespace gbr::gltf {
namespace {

constexpr const char* kDraco = "KHR_draco_mesh_compression";

std::string whyUnsupported(const std::string& extension) {
    if (extension == kDraco) return " (Draco-compressed meshes: tinygltf 2.7 has no Draco decoder)";
    return "";
}

// True when accessor `index` is missing or has no data of its own (no bufferView, no sparse):
// what a Draco-compressed primitive's accessors look like.
bool accessorWithoutData(const nlohmann::json& doc, const nlohmann::json& index) {
    if (!index.is_number_unsigned()) return false;  // malformed: tinygltf's checks name it
    const auto accessors = doc.find("accessors");
    if (accessors == doc.end() || !accessors->is_array()) return false;
    const auto i = index.get<std::size_t>();
    if (i >= accessors->size()) return false;
    const nlohmann::json& accessor = (*accessors)[i];
    return accessor.is_object() && !accessor.contains("bufferView") && !accessor.contains("sparse");
}

// A primitive compressed with Draco whose indices or attributes carry no data without it.
bool dracoWithoutFallback(const nlohmann::json& doc, const nlohmann::json& primitive) {
    if (!primitive.is_object()) return false;
    const auto extensions = primitive.find("extensions");
    if (extensions == primitive.end() || !extensions->is_object() || !extensions->contains(kDraco))
        return false;
    if (const auto indices = primitive.find("indices");
        indices != primitive.end() && accessorWithoutData(doc, *indices))
        return true;
    if (const auto attributes = primitive.find("attributes");
        attributes != primitive.end() && attributes->is_object())
        for (const auto& [name, index] : attributes->items())
            if (accessorWithoutData(doc, index)) return true;
    return false;
}

}  // namespace

const std::set<std::string>& supportedExtensions() {
    static const std::set<std::string> s{"KHR_lights_punctual", "KHR_texture_transform",
                                         "KHR_materials_emissive_strength",
                                         "KHR_mesh_quantization"};
    return s;
}

Result<void> checkRequiredExtensions(const std::string& file, const nlohmann::json& doc) {
    if (!doc.is_object()) return {};
    if (const auto required = doc.find("extensionsRequired");
        required != doc.end() && required->is_array()) {
        std::string missing;
        for (const auto& entry : *required) {
            if (!entry.is_string() || supportedExtensions().contains(entry.get<std::string>())) continue;
            const std::string name = entry.get<std::string>();
            missing += (missing.empty() ? "" : ", ") + name + whyUnsupported(name);
        }
        if (!missing.empty())
            return badInput(file + ": extensionsRequired: unsupported extension " + missing);
    }
    const auto meshes = doc.find("meshes");
    if (meshes == doc.end() || !meshes->is_array()) return {};
    for (std::size_t m = 0; m < meshes->size(); ++m) {
        const nlohmann::json& mesh = (*meshes)[m];
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        const nlohmann::json& primitives = mesh["primitives"];
        for (std::size_t p = 0; p < primitives.size(); ++p)
            if (dracoWithoutFallback(doc, primitives[p]))
                return badInput(file + ": meshes[" + std::to_string(m) + "].primitives[" +
                                std::to_string(p) + "]: compressed with " + kDraco +
                                " and no uncompressed fallback" + whyUnsupported(kDraco));
    }
    return {};
}

}  // namespace gbr::gltf
