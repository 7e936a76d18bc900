// The scene on the GPU: meshes, textures and the material table, uploaded once and read by
// every pass that draws surfaces. Draws keep world transforms in double; passes compose them
// with the view on the CPU.
#pragma once

#include "gl/buffer.h"
#include "gl/buffer_texture.h"
#include "gl/texture.h"
#include "gl/vertex_array.h"
#include "scene/scene.h"
#include "util/error.h"

#include <glm/glm.hpp>

#include <vector>

namespace gbr {

struct GpuMesh {
    gl::VertexArray vertex_array;
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei index_count = 0;
};

// One instance ready to draw, with the material values the vertex/fragment stage needs.
struct SurfaceDraw {
    int mesh = 0;
    glm::dmat4 transform{1.0};
    std::uint32_t material = 0;
    std::uint32_t object = 0;
    glm::vec4 base_color{1.0f};  // rgb colour, a opacity
    bool transparent = false;
    bool double_sided = false;
    bool flip_winding = false;   // negative determinant: front faces are clockwise on screen
    float alpha_cutoff = -1.0f;  // >= 0 for alpha-masked materials
    int base_texture = -1;       // index into SceneResources::textures
    int base_texture_uv = -1;
    glm::mat3 base_uv_transform{1.0f};  // KHR_texture_transform
    int normal_texture = -1;
    int normal_texture_uv = -1;
    glm::mat3 normal_uv_transform{1.0f};
    float normal_scale = 1.0f;
    int emissive_texture = -1;
    int emissive_texture_uv = -1;
    glm::mat3 emissive_uv_transform{1.0f};
    int metallic_roughness_texture = -1;
    int metallic_roughness_texture_uv = -1;
    glm::mat3 metallic_roughness_uv_transform{1.0f};
};

class SceneResources {
public:
    static Result<SceneResources> upload(const Scene& scene);

    std::vector<GpuMesh> meshes;
    std::vector<gl::Texture2D> textures;
    gl::BufferTexture materials;  // GpuMaterial[] as RGBA32F texels
    std::vector<SurfaceDraw> draws;
};

}  // namespace gbr
