// The walk over a glTF file: extensions, the default scene's node tree, meshes into
// instances, and (as_scene) camera and lights. The pieces live in gltf_*.cpp.
#include "scene/gltf_loader.h"

#include "scene/default_rig.h"
#include "scene/framing.h"
#include "scene/gltf_camera.h"
#include "scene/gltf_context.h"
#include "scene/gltf_extensions.h"
#include "scene/gltf_file.h"
#include "scene/gltf_lights.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_primitives.h"
#include "util/file_read.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <new>
#include <set>

namespace gbr {
namespace gltf {
namespace {

// Deeper node trees than this are refused: no real asset comes close, and a hostile one should
// end in a message rather than in a long walk.
constexpr std::size_t kMaxNodeDepth = 1024;

// Unsupported required extensions were refused before parsing (gltf_extensions.h); the others
// the file uses are named once each.
Result<void> checkExtensions(const Context& ctx) {
    for (const auto& ext : ctx.model.extensionsUsed)
        if (!supportedExtensions().contains(ext))
            ctx.warn("extensionsUsed", ext + " is not supported and is ignored");
    return {};
}

Result<glm::dmat4> localTransform(const Context& ctx, const tinygltf::Node& n,
                                  const std::string& node) {
    const auto finite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16 || !finite(n.matrix))
            return std::unexpected(ctx.error(node + ".matrix", "must be 16 finite numbers"));
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[static_cast<std::size_t>(c * 4 + r)];
        return m;
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (!n.translation.empty()) {
        if (n.translation.size() != 3 || !finite(n.translation))
            return std::unexpected(ctx.error(node + ".translation", "must be 3 finite numbers"));
        t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
    }
    if (!n.rotation.empty()) {
        if (n.rotation.size() != 4 || !finite(n.rotation))
            return std::unexpected(ctx.error(node + ".rotation", "must be 4 finite numbers"));
        glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // (w, x, y, z)
        const double len = glm::length(q);
        if (!(len > 1e-12))
            return std::unexpected(ctx.error(node + ".rotation", "is a zero quaternion"));
        r = glm::mat4_cast(q / len);
    }
    if (!n.scale.empty()) {
        if (n.scale.size() != 3 || !finite(n.scale))
            return std::unexpected(ctx.error(node + ".scale", "must be 3 finite numbers"));
        s = glm::scale(glm::dmat4(1.0), glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    }
    return t * r * s;
}

// The importer's walk, with what it gathers on the way.
class Importer {
public:
    explicit Importer(Context& ctx) : ctx_(ctx) {}

    Result<void> run();

private:
    Result<std::vector<int>> roots(std::string& scene_name);
    Result<void> visit(int node, const glm::dmat4& world);
    Result<const std::vector<int>*> sceneMeshes(int mesh);

    static constexpr int kUnvisited = -2;  // parent_ value of a node not reached yet (-1: root)

    Context& ctx_;
    std::vector<int> parent_;
    std::map<int, std::vector<int>> meshes_;  // glTF mesh -> Scene::meshes (one per primitive)
    std::set<std::string> skipped_modes_;
    std::vector<std::string> skipped_prims_;
    int next_object_ = 0;
    std::size_t first_instance_ = 0;
    bool warned_skin_ = false, warned_morph_ = false;
    struct CameraNode {
        glm::dmat4 world;
        int node;
    };
    std::map<int, CameraNode> cameras_;  // glTF camera -> the first node that places it
    struct LightNode {
        const tinygltf::Value* ext;
        glm::dmat4 world;
        std::string node;
    };
    std::vector<LightNode> lights_;
};

Result<std::vector<int>> Importer::roots(std::string& scene_name) {
    const auto& m = ctx_.model;
    if (m.scenes.empty()) {
        // No scene: glTF leaves it to the viewer; show every node without a parent.
        std::vector<char> child(m.nodes.size(), 0);
        for (const auto& n : m.nodes)
            for (int c : n.children)
                if (c >= 0 && static_cast<std::size_t>(c) < m.nodes.size())
                    child[static_cast<std::size_t>(c)] = 1;
        std::vector<int> out;
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            if (!child[i]) out.push_back(static_cast<int>(i));
        scene_name = "nodes";
        if (!out.empty()) ctx_.note("no scenes: showing every root node");
        return out;
    }
    int s = m.defaultScene;
    if (s >= static_cast<int>(m.scenes.size()))
        return std::unexpected(ctx_.error("scene", "scene " + std::to_string(s) +
                                                       " does not exist (the file has " +
                                                       std::to_string(m.scenes.size()) + ")"));
    if (s < 0) s = 0;
    scene_name = indexed("scenes", static_cast<std::size_t>(s));
    return m.scenes[static_cast<std::size_t>(s)].nodes;
}

// Mirroring node transforms need no mesh copy: the renderers flip the front face of every
// instance whose transform has a negative determinant (glFrontFace / det_sign), as they do for
// mirrored scene-file objects, so one Scene mesh serves every node that uses the glTF mesh.
Result<const std::vector<int>*> Importer::sceneMeshes(int mesh) {
    if (const auto it = meshes_.find(mesh); it != meshes_.end()) return &it->second;
    std::vector<int> out;
    const auto& g = ctx_.model.meshes[static_cast<std::size_t>(mesh)];
    for (std::size_t p = 0; p < g.primitives.size(); ++p) {
        const auto& prim = g.primitives[p];
        int material = ctx_.options.material_override;
        std::optional<int> normal_uv;
        if (material < 0) {
            auto mat = importMaterial(ctx_, prim.material);
            if (!mat) return std::unexpected(mat.error());
            material = *mat;
            normal_uv = normalMapTexcoord(ctx_, prim.material);
        }
        auto built = buildPrimitive(ctx_, mesh, static_cast<int>(p), material, normal_uv);
        if (!built) return std::unexpected(built.error());
        if (!*built) {
            static constexpr std::array<const char*, 4> kNames{"POINTS", "LINES", "LINE_LOOP",
                                                               "LINE_STRIP"};
            skipped_modes_.insert(kNames[static_cast<std::size_t>(prim.mode)]);
            skipped_prims_.push_back(primitiveElement(mesh, static_cast<int>(p)));
            continue;
        }
        if (!prim.targets.empty() && !warned_morph_) {
            ctx_.warn(primitiveElement(mesh, static_cast<int>(p)),
                      "morph targets are not supported; the base shape is drawn");
            warned_morph_ = true;
        }
        out.push_back(static_cast<int>(ctx_.scene.meshes.size()));
        ctx_.scene.meshes.push_back(std::move(**built));
    }
    return &(meshes_[mesh] = std::move(out));
}

Result<void> Importer::visit(int root, const glm::dmat4& parent_world) {
    const auto& m = ctx_.model;
    struct Item {
        int node;
        int parent;
        glm::dmat4 parent_world;
        std::size_t depth;
    };
    std::vector<Item> stack{{root, -1, parent_world, 1}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        const int n = item.node;
        const std::string node = indexed("nodes", static_cast<std::size_t>(std::max(n, 0)));
        if (n < 0 || static_cast<std::size_t>(n) >= m.nodes.size())
            return std::unexpected(ctx_.error(
                item.parent < 0
                    ? "scene"
                    : indexed("nodes", static_cast<std::size_t>(item.parent)) + ".children",
                "node " + std::to_string(n) + " does not exist (the file has " +
                    std::to_string(m.nodes.size()) + ")"));
        if (parent_[static_cast<std::size_t>(n)] != kUnvisited) {
            // Either the node is its own ancestor (a cycle) or it has two parents; both break
            // glTF's rule that nodes form a tree, and both could make the walk explode.
            for (int a = item.parent; a >= 0; a = parent_[static_cast<std::size_t>(a)])
                if (a == n)
                    return std::unexpected(ctx_.error(
                        node, "node cycle: it is its own ancestor (via " +
                                  indexed("nodes", static_cast<std::size_t>(item.parent)) +
                                  ".children)"));
            return std::unexpected(ctx_.error(node, "is reached twice (nodes must form a tree)"));
        }
        parent_[static_cast<std::size_t>(n)] = item.parent;
        if (item.depth > kMaxNodeDepth)
            return std::unexpected(
                ctx_.error(node, "node tree deeper than " + std::to_string(kMaxNodeDepth)));
        const auto& g = m.nodes[static_cast<std::size_t>(n)];
        auto local = localTransform(ctx_, g, node);
        if (!local) return std::unexpected(local.error());
        const glm::dmat4 world = item.parent_world * *local;

        if (g.mesh >= 0) {
            if (static_cast<std::size_t>(g.mesh) >= m.meshes.size())
                return std::unexpected(ctx_.error(
                    node + ".mesh", "mesh " + std::to_string(g.mesh) + " does not exist"));
            if (g.skin >= 0 && !warned_skin_) {
                ctx_.warn(node, "skins are not supported; the mesh is drawn in its bind pose");
                warned_skin_ = true;
            }
            const double det = glm::determinant(glm::dmat3(world));
            if (!std::isfinite(det))
                return std::unexpected(ctx_.error(node, "world transform is not finite"));
            if (std::abs(det) < 1e-300) {
                ctx_.note(node + ": zero scale, its mesh is not drawn");
            } else {
                auto list = sceneMeshes(g.mesh);
                if (!list) return std::unexpected(list.error());
                const int object = ctx_.options.object >= 0 ? ctx_.options.object : next_object_++;
                for (int mesh : **list) {
                    Instance inst;
                    inst.mesh = mesh;
                    inst.transform = world;
                    inst.material_override = ctx_.options.material_override;
                    inst.object = object;
                    ctx_.scene.instances.push_back(inst);
                }
            }
        }
        if (g.camera >= 0 && !cameras_.contains(g.camera)) cameras_[g.camera] = CameraNode{world, n};
        if (const auto it = g.extensions.find("KHR_lights_punctual"); it != g.extensions.end())
            lights_.push_back(LightNode{&it->second, world, node});
        for (auto c = g.children.rbegin(); c != g.children.rend(); ++c)
            stack.push_back(Item{*c, n, world, item.depth + 1});
    }
    return {};
}

Result<void> Importer::run() {
    if (auto r = checkExtensions(ctx_); !r) return r;
    Scene& scene = ctx_.scene;
    if (scene.materials.empty()) scene.materials.push_back(defaultMaterial());
    first_instance_ = scene.instances.size();
    for (const Instance& inst : scene.instances)
        next_object_ = std::max(next_object_, inst.object + 1);
    parent_.assign(ctx_.model.nodes.size(), kUnvisited);

    std::string scene_name;
    auto root_list = roots(scene_name);
    if (!root_list) return std::unexpected(root_list.error());
    for (int root : *root_list)
        if (auto r = visit(root, ctx_.options.parent_transform); !r) return r;

    if (!skipped_prims_.empty()) {
        std::string modes, prims;
        for (const auto& mode : skipped_modes_) modes += (modes.empty() ? "" : ", ") + mode;
        for (std::size_t i = 0; i < skipped_prims_.size() && i < 4; ++i)
            prims += (i ? ", " : "") + skipped_prims_[i];
        if (skipped_prims_.size() > 4)
            prims += " and " + std::to_string(skipped_prims_.size() - 4) + " more";
        const std::string problem = "primitive mode " + modes + " is not supported (" + prims + ")";
        if (scene.instances.size() == first_instance_)
            return std::unexpected(ctx_.error("meshes", "nothing would render: " + problem));
        ctx_.warn("meshes", problem + "; those primitives are skipped");
    }
    if (scene.instances.size() == first_instance_)
        return std::unexpected(
            ctx_.error(scene_name, "nothing would render: no node with a triangle mesh"));
    if (!ctx_.options.as_scene) return {};

    // Every camera a node places can be chosen with --camera; the lowest-numbered one is the
    // default.
    for (const auto& [camera, placed] : cameras_) {
        auto imported = importCamera(ctx_, camera, placed.world, placed.node);
        if (!imported) return std::unexpected(imported.error());
        scene.cameras.push_back(std::move(*imported));
    }
    if (!scene.cameras.empty()) {
        scene.camera = scene.cameras.front().camera;
        scene.active_camera = 0;
        applyCameraAspect(ctx_, scene.cameras.front());
    } else {
        scene.camera = framingCamera(scene, double(scene.image.width) / scene.image.height);
        scene.framing_camera = true;
        ctx_.note("no camera: the framing camera looks at the model from the front and above "
                  "(--camera auto)");
    }
    const std::size_t first_light = scene.lights.size();
    for (const LightNode& l : lights_)
        if (auto r = importLight(ctx_, *l.ext, l.world, l.node); !r) return r;
    if (scene.lights.size() == first_light) {
        applyDefaultRig(scene);
        ctx_.note("no KHR_lights_punctual light: the default rig lights the model, " +
                  describeDefaultRig() + " (x k_ambient 0.1 of the glTF materials)");
    }
    scene.image.background = glm::dvec3(kGltfBackground);
    ctx_.note("background: neutral grey " + num(kGltfBackground) + " (linear)");
    return {};
}

// What appendGltf restores when an import fails halfway, so the caller's scene is unchanged.
struct SceneSizes {
    explicit SceneSizes(const Scene& s)
        : materials(s.materials.size()),
          lights(s.lights.size()),
          meshes(s.meshes.size()),
          instances(s.instances.size()),
          textures(s.textures.size()),
          warnings(s.warnings.size()),
          notes(s.notes.size()),
          cameras(s.cameras.size()),
          active_camera(s.active_camera),
          camera(s.camera),
          image(s.image),
          ambient(s.ambient),
          environment(s.environment),
          framing_camera(s.framing_camera),
          default_lights(s.default_lights) {}
    void restore(Scene& s) const {
        s.materials.resize(materials);
        s.lights.resize(lights);
        s.meshes.resize(meshes);
        s.instances.resize(instances);
        s.textures.resize(textures);
        s.warnings.resize(warnings);
        s.notes.resize(notes);
        s.cameras.resize(cameras);
        s.active_camera = active_camera;
        s.camera = camera;
        s.image = image;
        s.ambient = ambient;
        s.environment = environment;
        s.framing_camera = framing_camera;
        s.default_lights = default_lights;
    }
    std::size_t materials, lights, meshes, instances, textures, warnings, notes, cameras;
    int active_camera;
    Camera camera;
    ImageSettings image;
    glm::dvec3 ambient;
    double environment;
    bool framing_camera, default_lights;
};

}  // namespace
}  // namespace gltf

Result<void> appendGltfFromMemory(Scene& scene, std::string_view bytes, const std::string& name,
                                  const gltf::FileSet& files, const GltfImportOptions& options) {
    const gltf::SceneSizes before(scene);
    Result<void> result;
    try {
        tinygltf::Model model;
        std::vector<std::string> warnings;
        result = gltf::readModel(bytes, name, files, model, warnings);
        if (result) {
            gltf::Context ctx{model, scene, options, name,
                              std::filesystem::path(name).filename().string(), {}, {}};
            gltf::Importer importer(ctx);
            result = importer.run();
            if (result)
                scene.warnings.insert(
                    scene.warnings.begin() + static_cast<std::ptrdiff_t>(before.warnings),
                    warnings.begin(), warnings.end());
        }
    } catch (const std::bad_alloc&) {
        result = runtimeError(name + ": out of memory while importing the glTF file");
    } catch (const std::exception& e) {
        result = badInput(name + ": glTF: " + e.what());
    }
    if (!result) before.restore(scene);
    return result;
}

Result<void> appendGltf(Scene& scene, const std::filesystem::path& file,
                        const GltfImportOptions& options) {
    Result<std::string> bytes;
    try {
        bytes = readFileCapped(file, gltf::kMaxGltfFileBytes);
    } catch (const std::bad_alloc&) {
        return runtimeError(file.string() + ": out of memory while reading the glTF file");
    }
    if (!bytes) return std::unexpected(std::move(bytes.error()));
    return appendGltfFromMemory(scene, *bytes, file.string(), gltf::FolderFileSet(file.parent_path()),
                                options);
}

}  // namespace gbr
