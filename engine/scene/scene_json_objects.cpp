// The `objects` section of gbr-scene/1 (SPEC 2): primitives and glTF meshes, their
// materials and transforms.
#include "scene/scene_json_sections.h"

#include "scene/gltf_loader.h"
#include "scene/primitives.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cctype>
#include <cmath>
#include <string_view>
#include <utility>
#include <vector>

namespace gbr::scene_json {
namespace {

constexpr int kMaxSegments = 1024;

// Identical primitives (same kind and segments) share one Mesh.
using PrimitiveCache = std::map<std::pair<PrimitiveKind, int>, int>;

bool hasGltfExtension(const std::string& mesh) {
    std::string extension = std::filesystem::path(mesh).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension == ".gltf" || extension == ".glb";
}

Result<glm::dmat4> readMatrix(const Node& node) {
    if (!node.json().is_array() || node.json().size() != 16)
        return node.error("expected an array of 16 numbers (column-major), got " +
                          (node.json().is_array() ? "an array of " + std::to_string(node.json().size())
                                                  : describeType(node.json())));
    glm::dmat4 matrix;
    double* values = glm::value_ptr(matrix);
    for (std::size_t i = 0; i < 16; ++i) {
        GBR_TRY_ASSIGN(values[i], readNumber(node.element(i)));
    }
    // Normals and bounds assume an affine, invertible placement (as glTF node matrices do).
    if (matrix[0][3] != 0.0 || matrix[1][3] != 0.0 || matrix[2][3] != 0.0 || matrix[3][3] != 1.0)
        return node.error("the last row (elements 3, 7, 11, 15) must be 0, 0, 0, 1: "
                          "projective transforms are not supported");
    const double det = glm::determinant(glm::dmat3(matrix));
    if (!std::isfinite(det) || det == 0.0) return node.error("matrix is singular (determinant 0)");
    return matrix;
}

// translate * Rz * Ry * Rx * scale: the Euler angles apply X first, then Y, then Z.
Result<glm::dmat4> readTransform(const Node& node) {
    if (auto matrix = node.find("matrix")) {
        for (std::string_view key : {"translate", "rotate_deg", "scale"}) {
            if (node.find(key))
                return errorAt(node.file(), node.childPath(key),
                               "an object takes either matrix or translate/rotate_deg/scale, not both");
        }
        return readMatrix(*matrix);
    }
    glm::dvec3 translate{0.0}, rotate_deg{0.0}, scale{1.0};
    if (auto t = node.find("translate")) {
        GBR_TRY_ASSIGN(translate, readVec3(*t));
    }
    if (auto r = node.find("rotate_deg")) {
        GBR_TRY_ASSIGN(rotate_deg, readVec3(*r));
    }
    if (auto s = node.find("scale")) {
        GBR_TRY_ASSIGN(scale, readVec3(*s));
        if (scale.x == 0.0 || scale.y == 0.0 || scale.z == 0.0)
            return s->error("components must be nonzero, got " + formatVec3(scale));
    }
    const glm::dvec3 radians = glm::radians(rotate_deg);
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
    m = glm::rotate(m, radians.z, glm::dvec3(0.0, 0.0, 1.0));
    m = glm::rotate(m, radians.y, glm::dvec3(0.0, 1.0, 0.0));
    m = glm::rotate(m, radians.x, glm::dvec3(1.0, 0.0, 0.0));
    return glm::scale(m, scale);
}

// The object's `material`: its index, or -1 for null/absent.
Result<int> readMaterialRef(const Node& node, const MaterialIndex& materials) {
    const auto material = node.find("material");
    if (!material || material->json().is_null()) return -1;
    GBR_TRY_ASSIGN(const std::string name, readString(*material));
    auto it = materials.find(name);
    if (it == materials.end()) {
        std::vector<std::string_view> names;
        for (const auto& entry : materials) names.push_back(entry.first);
        return material->error("unknown material '" + name + "'" + didYouMean(nearestName(name, names)));
    }
    return it->second;
}

Result<int> primitiveMesh(const Node& node, PrimitiveKind kind, PrimitiveCache& cache, Scene& scene) {
    int segments = defaultSegments(kind);
    if (auto s = node.find("segments")) {
        if (kind == PrimitiveKind::Cube) return s->error("the cube has no segments");
        const int min = kind == PrimitiveKind::Plane ? 1 : 3;
        GBR_TRY_ASSIGN(segments, readInteger(*s, min, kMaxSegments));
    }
    auto [it, inserted] = cache.try_emplace({kind, segments}, static_cast<int>(scene.meshes.size()));
    if (inserted) {
        Mesh mesh = makePrimitive(kind, segments);
        mesh.material = 0;
        scene.meshes.push_back(std::move(mesh));
    }
    return it->second;
}

Result<void> readGltfObject(const Node& node, const Node& mesh_node, const std::string& relative,
                            const ParseContext& context, const MaterialIndex& materials, int object,
                            Scene& scene) {
    if (auto s = node.find("segments")) return s->error("only built-in primitives take segments");
    const std::filesystem::path path = (context.base_dir / relative).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return mesh_node.error("glTF file '" + relative + "' not found (looked for '" + path.string() + "')");
    GltfImportOptions options;
    GBR_TRY_ASSIGN(options.parent_transform, readTransform(node));
    GBR_TRY_ASSIGN(options.material_override, readMaterialRef(node, materials));
    options.object = object;
    if (auto imported = appendGltf(scene, path, options); !imported)
        return mesh_node.error(imported.error().message);
    return {};
}

Result<void> readObject(const Node& object, std::size_t i, const ParseContext& context,
                        const MaterialIndex& materials, PrimitiveCache& primitives, Scene& scene) {
    GBR_TRY(checkObject(object, {"mesh", "segments", "material", "translate", "rotate_deg",
                                 "scale", "matrix"}));
    GBR_TRY_ASSIGN(const Node mesh_node, object.require("mesh"));
    GBR_TRY_ASSIGN(const std::string mesh, readString(mesh_node));
    const int object_index = static_cast<int>(i);
    if (auto kind = primitiveFromName(mesh)) {
        Instance instance;
        instance.object = object_index;
        GBR_TRY_ASSIGN(instance.mesh, primitiveMesh(object, *kind, primitives, scene));
        GBR_TRY_ASSIGN(instance.transform, readTransform(object));
        GBR_TRY_ASSIGN(const int material, readMaterialRef(object, materials));
        instance.material_override = material >= 0 ? material : 0;
        scene.instances.push_back(instance);
        return {};
    }
    if (hasGltfExtension(mesh))
        return readGltfObject(object, mesh_node, mesh, context, materials, object_index, scene);
    static constexpr std::string_view kPrimitives[] = {"plane", "cube", "sphere", "cylinder", "torus"};
    const std::string_view nearest = nearestName(mesh, kPrimitives);
    return mesh_node.error("unknown primitive '" + mesh + "' (" +
                           (nearest.empty() ? "" : "did you mean '" + std::string(nearest) + "'? ") +
                           "expected plane, cube, sphere, cylinder, torus, or a .gltf/.glb path)");
}

}  // namespace

void readObjects(const Node& node, const ParseContext& context, const MaterialIndex& materials,
                 Scene& scene, ProblemList& problems) {
    if (!problems.check(checkArray(node))) return;
    PrimitiveCache primitives;
    for (std::size_t i = 0; i < node.json().size(); ++i)
        problems.check(readObject(node.element(i), i, context, materials, primitives, scene));
}

}  // namespace gbr::scene_json
