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

// A material texture as a draw samples it: the texture, the UV set it reads and its
// KHR_texture_transform.
struct SurfaceTexture {
    int texture = -1;  // index into SceneResources::textures; -1: none
    int uv_set = -1;
    glm::mat3 uv_transform{1.0f};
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
    SurfaceTexture base_texture;
    SurfaceTexture normal_texture;
    float normal_scale = 1.0f;
    SurfaceTexture emissive_texture;
    SurfaceTexture metallic_roughness_texture;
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
