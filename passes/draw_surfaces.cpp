#include "passes/draw_surfaces.h"

#include "passes/bindings.h"
#include "passes/pass_state.h"

namespace gbr {

namespace {

// A material texture's UV set (-1 without a texture) and transform, the uniforms of
// shaders/common/surface.glsl, and the texture on its unit.
void setSurfaceTexture(const SceneResources& scene, const gl::Program& program, const char* uv_set_uniform,
                       const char* transform_uniform, const SurfaceTexture& t, unsigned unit) {
    program.set(uv_set_uniform, t.texture >= 0 ? t.uv_set : -1);
    program.set(transform_uniform, t.uv_transform);
    if (t.texture >= 0) scene.textures[std::size_t(t.texture)].bind(unit);
}

}  // namespace

std::size_t drawSurface(const SceneResources& scene, const ViewSetup& view,
                        const gl::Program& program, const SurfaceDraw& d, const gl::Buffer* indices,
                        FaceCulling single_sided) {
    // Composed in double so large world coordinates cancel before the cast (4.3): model-view
    // places the vertex for the rasteriser, model-shading for the lighting (frame/view.h).
    const glm::dmat4 model_view = view.view * d.transform;
    program.set("u_model_view", glm::mat4(model_view));
    program.set("u_draw_projection", glm::mat4(view.projection));
    program.set("u_model_shading", glm::mat4(view.worldToShading() * d.transform));
    program.set("u_normal_matrix", glm::mat4(glm::transpose(glm::inverse(model_view))));
    program.set("u_material", d.material);
    program.set("u_object", d.object);
    program.set("u_base_color", d.base_color);
    program.set("u_double_sided", d.double_sided ? 1 : 0);
    program.set("u_alpha_cutoff", d.alpha_cutoff);
    program.set("u_det_sign", d.flip_winding ? -1.0f : 1.0f);
    program.set("u_normal_scale", d.normal_scale);
    setSurfaceTexture(scene, program, "u_base_texture_uv", "u_base_uv_transform", d.base_texture,
                      binding::kUnitBaseTexture);
    setSurfaceTexture(scene, program, "u_normal_texture_uv", "u_normal_uv_transform", d.normal_texture,
                      binding::kUnitNormalTexture);
    setSurfaceTexture(scene, program, "u_emissive_texture_uv", "u_emissive_uv_transform", d.emissive_texture,
                      binding::kUnitEmissiveTexture);
    setSurfaceTexture(scene, program, "u_metallic_roughness_texture_uv", "u_metallic_roughness_uv_transform",
                      d.metallic_roughness_texture, binding::kUnitMetallicRoughnessTexture);
    applyFaceCulling(d.double_sided ? FaceCulling::None : single_sided);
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
    applyFaceCulling(FaceCulling::None);
}

std::size_t drawSurfaces(const SceneResources& scene, const ViewSetup& view,
                         const gl::Program& program, SurfaceSet set, FaceCulling single_sided) {
    program.use();
    std::size_t triangles = 0;
    for (const SurfaceDraw& d : scene.draws) {
        if (d.transparent != (set == SurfaceSet::Transparent)) continue;
        triangles += drawSurface(scene, view, program, d, nullptr, single_sided);
    }
    resetSurfaceState();
    return triangles;
}

}  // namespace gbr
