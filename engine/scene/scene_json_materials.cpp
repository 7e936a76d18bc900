// The `materials` section of gbr-scene/1 (SPEC 2): named Phong/toon materials, the energy
// rule, and their image textures.
#include "scene/scene_json_sections.h"

#include "scene/texture_io.h"

#include <cstdio>

namespace gbr::scene_json {
namespace {

constexpr std::string_view kDefaultMaterialName = "default";
constexpr double kEnergyTolerance = 1e-6;

Result<ShadingModel> readModel(const Node& node) {
    GBR_TRY_ASSIGN(const std::string name, readString(node));
    if (name == "phong") return ShadingModel::Phong;
    if (name == "toon") return ShadingModel::Toon;
    return node.error("unknown model '" + name + "' (expected phong or toon)");
}

// Loads (or reuses) the texture at `node`, relative to the scene file.
Result<int> readTexture(const Node& node, const ParseContext& context, Scene& scene) {
    GBR_TRY_ASSIGN(const std::string relative, readString(node));
    if (relative.empty()) return node.error("texture path is empty");
    const std::filesystem::path path = (context.base_dir / relative).lexically_normal();
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        if (scene.textures[i].name == path.string()) return static_cast<int>(i);
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return node.error("texture file '" + relative + "' not found (looked for '" + path.string() + "')");
    auto texture = loadTextureFile(path, /*srgb=*/true);
    if (!texture) return node.error(texture.error().message);
    scene.textures.push_back(std::move(*texture));
    return static_cast<int>(scene.textures.size() - 1);
}

// The energy rule of SPEC 2: each k in [0, 1] and k_a + k_d + k_s <= 1 (+1e-6). With
// --allow-energy-gain only k >= 0 remains, and the excess becomes a warning. The message
// shows each term and marks the ones the file left at their defaults, since those are
// usually the surprise ("I only set k_specular").
Result<void> checkEnergy(const Node& node, const Material& m, const ParseContext& context,
                         Scene& scene) {
    const double sum = m.k_ambient + m.k_diffuse + m.k_specular;
    if (sum <= 1.0 + kEnergyTolerance) return {};
    const auto term = [&](std::string_view key, double value) {
        std::string text = std::string(key) + " " + formatNumber(value);
        if (!node.find(key)) text += " (default)";
        return text;
    };
    char rounded[32];  // 0.1 + 0.6 + 0.5 reads better as 1.2 than 1.2000000000000002
    std::snprintf(rounded, sizeof rounded, "%.6g", sum);
    const std::string problem = term("k_ambient", m.k_ambient) + " + " +
                                term("k_diffuse", m.k_diffuse) + " + " +
                                term("k_specular", m.k_specular) + " = " + rounded +
                                " > 1: the material reflects more light than it receives";
    if (!context.options.allow_energy_gain)
        return node.error(problem + " (each k must be in [0, 1] and their sum <= 1; "
                                    "--allow-energy-gain permits it)");
    scene.warnings.push_back(context.file + ": " + node.path() + ": " + problem +
                             " (allowed by --allow-energy-gain)");
    return {};
}

Result<Material> readMaterial(const Node& node, const std::string& name, const ParseContext& context,
                              Scene& scene) {
    GBR_TRY(checkObject(node, {"color", "texture", "specular_color", "k_ambient", "k_diffuse",
                               "k_specular", "shininess", "emission", "opacity", "double_sided",
                               "model", "toon_bands"}));
    Material m;
    m.name = name;
    if (auto color = node.find("color")) {
        GBR_TRY_ASSIGN(m.color, readVec3(*color, closed(0.0, 1.0)));
    }
    if (auto specular = node.find("specular_color")) {
        GBR_TRY_ASSIGN(m.specular_color, readVec3(*specular, closed(0.0, 1.0)));
    }
    const Interval k_range = context.options.allow_energy_gain ? atLeast(0.0) : closed(0.0, 1.0);
    if (auto k = node.find("k_ambient")) {
        GBR_TRY_ASSIGN(m.k_ambient, readNumber(*k, k_range));
    }
    if (auto k = node.find("k_diffuse")) {
        GBR_TRY_ASSIGN(m.k_diffuse, readNumber(*k, k_range));
    }
    if (auto k = node.find("k_specular")) {
        GBR_TRY_ASSIGN(m.k_specular, readNumber(*k, k_range));
    }
    GBR_TRY(checkEnergy(node, m, context, scene));
    if (auto shininess = node.find("shininess")) {
        GBR_TRY_ASSIGN(m.shininess, readNumber(*shininess, atLeast(0.0)));
    }
    if (auto emission = node.find("emission")) {
        GBR_TRY_ASSIGN(m.emission, readVec3(*emission, atLeast(0.0)));
    }
    if (auto opacity = node.find("opacity")) {
        GBR_TRY_ASSIGN(m.opacity, readNumber(*opacity, closed(0.0, 1.0)));
    }
    if (m.opacity < 1.0) m.alpha_mode = AlphaMode::Blend;
    if (auto double_sided = node.find("double_sided")) {
        GBR_TRY_ASSIGN(m.double_sided, readBool(*double_sided));
    }
    if (auto model = node.find("model")) {
        GBR_TRY_ASSIGN(m.model, readModel(*model));
    }
    if (auto bands = node.find("toon_bands")) {
        GBR_TRY_ASSIGN(m.toon_bands, readInteger(*bands, 2, 256));
    }
    if (auto texture = node.find("texture")) {
        GBR_TRY_ASSIGN(m.base_texture.texture, readTexture(*texture, context, scene));
    }
    return m;
}

}  // namespace

MaterialIndex readMaterials(const Node& node, const ParseContext& context, Scene& scene,
                            ProblemList& problems) {
    MaterialIndex index{{std::string(kDefaultMaterialName), 0}};
    if (!node.json().is_object()) {
        problems.add(node.error("expected an object of named materials, got " + describeType(node.json())).error());
        return index;
    }
    for (const auto& [name, value] : node.json().items()) {
        const Node material_node(value, node.childPath(name), context.file);
        if (name.empty()) {
            problems.add(material_node.error("material names must not be empty").error());
            continue;
        }
        if (name == kDefaultMaterialName) {
            problems.add(material_node.error("'default' is the built-in default material; choose another name").error());
            continue;
        }
        auto material = readMaterial(material_node, name, context, scene);
        if (!problems.check(material)) {
            index.emplace(name, 0);
            continue;
        }
        index.emplace(name, static_cast<int>(scene.materials.size()));
        scene.materials.push_back(std::move(*material));
    }
    return index;
}

}  // namespace gbr::scene_json
