#include "passes/draw_surfaces.h"

#include "passes/bindings.h"

namespace gbr {

std::size_t drawSurface(const SceneResources& scene, const ViewSetup& view,
                        const gl::Program& program, const SurfaceDraw& d, const gl::Buffer* indices) {
    // Composed in double so large world coordinates cancel before the cast (4.3): model-view
    // places the vertex for the rasteriser, model-shading for the lighting (frame/view.h).
    const glm::dmat4 model_view = view.view * d.transform;
    program.set("u_model_view", glm::mat4(model_view));
    program.set("u_model_shading", glm::mat4(view.worldToShading() * d.transform));
    program.set("u_normal_matrix", glm::mat4(glm::transpose(glm::inverse(model_view))));
    program.set("u_material", d.material);
    program.set("u_object", d.object);
    program.set("u_base_color", d.base_color);
    program.set("u_double_sided", d.double_sided ? 1 : 0);
    program.set("u_alpha_cutoff", d.alpha_cutoff);
    program.set("u_base_texture_uv", d.base_texture >= 0 ? d.base_texture_uv : -1);
    program.set("u_base_uv_transform", d.base_uv_transform);
    program.set("u_det_sign", d.flip_winding ? -1.0f : 1.0f);
    program.set("u_normal_texture_uv", d.normal_texture >= 0 ? d.normal_texture_uv : -1);
    program.set("u_normal_uv_transform", d.normal_uv_transform);
    program.set("u_normal_scale", d.normal_scale);
    if (d.normal_texture >= 0)
        scene.textures[std::size_t(d.normal_texture)].bind(binding::kUnitNormalTexture);
    program.set("u_emissive_texture_uv", d.emissive_texture >= 0 ? d.emissive_texture_uv : -1);
    program.set("u_emissive_uv_transform", d.emissive_uv_transform);
    if (d.emissive_texture >= 0)
        scene.textures[std::size_t(d.emissive_texture)].bind(binding::kUnitEmissiveTexture);
    if (d.base_texture >= 0) scene.textures[std::size_t(d.base_texture)].bind(binding::kUnitBaseTexture);
    program.set("u_metallic_roughness_texture_uv", d.metallic_roughness_texture >= 0 ? d.metallic_roughness_texture_uv : -1);
    program.set("u_metallic_roughness_uv_transform", d.metallic_roughness_uv_transform);
    if (d.metallic_roughness_texture >= 0)
        scene.textures[std::size_t(d.metallic_roughness_texture)].bind(binding::kUnitMetallicRoughnessTexture);
    if (d.double_sided) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    }
    glFrontFace(d.flip_winding ? GL_CW : GL_CCW);
    const GpuMesh& mesh = scene.meshes[std::size_t(d.mesh)];
    mesh.vertex_array.bind();
    // A per-frame triangle order (the transparency sort) replaces the mesh's own indices for
    // this one draw; the element binding is VAO state, so it is put back right after.
    if (indices) glVertexArrayElementBuffer(mesh.vertex_array.id(), indices->id());
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    if (indices) glVertexArrayElementBuffer(mesh.vertex_array.id(), mesh.indices.id());
    return std::size_t(mesh.index_count) / 3;
}

void resetSurfaceState() {
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
}

std::size_t drawSurfaces(const SceneResources& scene, const ViewSetup& view,
                         const gl::Program& program, SurfaceSet set) {
    program.use();
    std::size_t triangles = 0;
    for (const SurfaceDraw& d : scene.draws) {
        if (d.transparent != (set == SurfaceSet::Transparent)) continue;
        triangles += drawSurface(scene, view, program, d);
    }
    resetSurfaceState();
    return triangles;
}

}  // namespace gbr
