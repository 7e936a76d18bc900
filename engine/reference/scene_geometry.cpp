#include "reference/scene_geometry.h"

#include "reference/message.h"

namespace gbr::reference {

namespace {

// The material instance k names, -1 being the default (materials[0], or SPEC 2's default
// material for hand-built scenes without materials).
Result<const Material*> resolveMaterial(const Scene& scene, std::size_t k) {
    const int index = scene.instances[k].material(scene.meshes);
    if (index < 0) return scene.materials.empty() ? &defaultMaterial() : &scene.materials[0];
    if (std::size_t(index) >= scene.materials.size())
        return badInput(message("reference: instances[", k, "]: material ", index,
                                " out of range (", scene.materials.size(), " materials)"));
    return &scene.materials[index];
}

Result<void> checkTexture(const Scene& scene, const TextureRef& ref, const Material& m) {
    if (!ref.valid()) return {};
    if (std::size_t(ref.texture) >= scene.textures.size())
        return badInput(message("reference: material '", m.name, "': texture ", ref.texture,
                                " out of range (", scene.textures.size(), " textures)"));
    const Texture& t = scene.textures[ref.texture];
    if (t.width < 1 || t.height < 1 ||
        t.rgba8.size() != std::size_t(t.width) * std::size_t(t.height) * 4)
        return badInput(message("reference: texture '", t.name, "': ", t.width, "x", t.height,
                                " does not match its ", t.rgba8.size(), " bytes"));
    if (ref.texcoord != 0 && ref.texcoord != 1)
        return badInput(message("reference: material '", m.name, "': texcoord ", ref.texcoord,
                                " is not 0 or 1"));
    return {};
}

Result<void> checkMaterial(const Scene& scene, const Material& m) {
    if (m.model == ShadingModel::Toon && m.toon_bands < 1)
        return badInput(message("reference: material '", m.name, "': toon_bands ", m.toon_bands,
                                " must be >= 1"));
    return checkTexture(scene, m.base_texture, m);
}

Result<void> checkMesh(const Mesh& mesh, std::size_t k) {
    for (std::size_t i = 0; i < mesh.triangle_count() * 3; ++i)
        if (mesh.indices[i] >= mesh.vertices.size())
            return badInput(message("reference: meshes[", k, "] (", mesh.name, "): indices[", i,
                                    "] = ", mesh.indices[i], " out of range (",
                                    mesh.vertices.size(), " vertices)"));
    return {};
}

}  // namespace


Result<SceneGeometry> buildSceneGeometry(const Scene& scene) {
    SceneGeometry geometry;
    geometry.scene = &scene;
    for (std::size_t k = 0; k < scene.meshes.size(); ++k)
        if (auto ok = checkMesh(scene.meshes[k], k); !ok) return std::unexpected(ok.error());

    std::size_t triangle_total = 0;
    for (std::size_t k = 0; k < scene.instances.size(); ++k) {
        const Instance& instance = scene.instances[k];
        if (instance.mesh < 0 || std::size_t(instance.mesh) >= scene.meshes.size())
            return badInput(message("reference: instances[", k, "]: mesh ", instance.mesh,
                                    " out of range (", scene.meshes.size(), " meshes)"));
        auto material = resolveMaterial(scene, k);
        if (!material) return std::unexpected(material.error());
        if (auto ok = checkMaterial(scene, **material); !ok) return std::unexpected(ok.error());
        InstanceFrame frame;
        frame.mesh = &scene.meshes[instance.mesh];
        frame.material = *material;
        frame.transform = instance.transform;
        const glm::dmat3 linear(instance.transform);
        frame.normal_matrix = glm::transpose(glm::inverse(linear));
        frame.det_sign = glm::determinant(linear) < 0.0 ? -1.0 : 1.0;
        frame.object = instance.object;
        geometry.has_transparent = geometry.has_transparent || frame.material->transparent();
        triangle_total += frame.mesh->triangle_count();
        geometry.instances.push_back(frame);
    }
    if (triangle_total > std::numeric_limits<std::uint32_t>::max() / 2)
        return badInput(message("reference: ", triangle_total,
                                " triangles is more than the BVH indexes"));

    std::vector<BvhTriangle> triangles;
    triangles.reserve(triangle_total);
    for (std::size_t k = 0; k < geometry.instances.size(); ++k) {
        const InstanceFrame& frame = geometry.instances[k];
        const Mesh& mesh = *frame.mesh;
        auto world = [&](std::uint32_t index) {
            const glm::dvec3 local(mesh.vertices[index].position);
            return glm::dvec3(frame.transform * glm::dvec4(local, 1.0));
        };
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            triangles.push_back(BvhTriangle{world(mesh.indices[3 * t]),
                                            world(mesh.indices[3 * t + 1]),
                                            world(mesh.indices[3 * t + 2]),
                                            std::uint32_t(k), std::uint32_t(t)});
        }
    }
    geometry.bvh = Bvh::build(std::move(triangles));
    return geometry;
}

}  // namespace gbr::reference
