#include "passes/scene_resources.h"

#include "lighting/gpu_tables.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

namespace gbr {

namespace {

GpuMesh uploadMesh(const Mesh& mesh) {
    GpuMesh gpu;
    gpu.vertices = gl::Buffer::fromSpan(mesh.name + " vertices", std::span<const Vertex>(mesh.vertices));
    gpu.indices =
        gl::Buffer::fromSpan(mesh.name + " indices", std::span<const std::uint32_t>(mesh.indices));
    gpu.index_count = GLsizei(mesh.indices.size());
    gpu.vertex_array = gl::VertexArray::create(mesh.name);
    const GLuint vao = gpu.vertex_array.id();
    glVertexArrayVertexBuffer(vao, 0, gpu.vertices.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, gpu.indices.id());
    struct Attribute {
        GLuint location;
        GLint size;
        std::size_t offset;
    };
    const Attribute attributes[] = {
        {0, 3, offsetof(Vertex, position)}, {1, 3, offsetof(Vertex, normal)},
        {2, 4, offsetof(Vertex, tangent)},  {3, 2, offsetof(Vertex, uv0)},
        {4, 2, offsetof(Vertex, uv1)},      {5, 4, offsetof(Vertex, color)},
    };
    for (const Attribute& a : attributes) {
        glEnableVertexArrayAttrib(vao, a.location);
        glVertexArrayAttribFormat(vao, a.location, a.size, GL_FLOAT, GL_FALSE, GLuint(a.offset));
        glVertexArrayAttribBinding(vao, a.location, 0);
    }
    return gpu;
}

gl::Texture2D uploadTexture(const Texture& t) {
    const int levels = 1 + int(std::floor(std::log2(double(std::max(t.width, t.height)))));
    // sRGB textures are decoded to linear by the sampler, before filtering, as the reference does.
    auto texture = gl::Texture2D::create(t.name, t.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, t.width,
                                         t.height, levels);
    glTextureSubImage2D(texture.id(), 0, 0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE,
                        t.rgba8.data());
    glGenerateTextureMipmap(texture.id());
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, t.sampler.min_filter);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, t.sampler.mag_filter);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, t.sampler.wrap_s);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, t.sampler.wrap_t);
    return texture;
}

SurfaceTexture surfaceTexture(const TextureRef& ref) {
    if (!ref.valid()) return {};
    return {ref.texture, ref.texcoord, glm::mat3(ref.uv_transform())};
}

}  // namespace

Result<SceneResources> SceneResources::upload(const Scene& scene) {
    SceneResources r;
    for (const Mesh& mesh : scene.meshes) r.meshes.push_back(uploadMesh(mesh));
    for (const Texture& texture : scene.textures) r.textures.push_back(uploadTexture(texture));
    const auto packed = packMaterials(scene.materials);
    r.materials.upload("material table", GL_RGBA32F, packed.data(), packed.size() * sizeof(GpuMaterial));
    for (const Instance& instance : scene.instances) {
        const Mesh& mesh = scene.meshes[std::size_t(instance.mesh)];
        if (mesh.indices.empty()) continue;
        const int material_index = std::max(0, instance.material(scene.meshes));
        const Material& m = scene.materials[std::size_t(material_index)];
        SurfaceDraw d;
        d.mesh = instance.mesh;
        d.transform = instance.transform;
        d.material = std::uint32_t(material_index);
        d.object = std::uint32_t(std::max(0, instance.object));
        d.base_color = glm::vec4(glm::vec3(m.color), float(m.opacity));
        d.transparent = m.transparent();
        d.double_sided = m.double_sided;
        d.flip_winding = glm::determinant(glm::dmat3(instance.transform)) < 0.0;
        d.alpha_cutoff = m.alpha_mode == AlphaMode::Mask ? float(m.alpha_cutoff) : -1.0f;
        d.base_texture = surfaceTexture(m.base_texture);
        d.normal_texture = surfaceTexture(m.normal_texture);
        if (m.normal_texture.valid()) d.normal_scale = float(m.normal_scale);
        d.emissive_texture = surfaceTexture(m.emissive_texture);
        d.metallic_roughness_texture = surfaceTexture(m.metallic_roughness_texture);
        r.draws.push_back(d);
    }
    return r;
}

}  // namespace gbr
