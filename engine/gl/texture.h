// GL textures with immutable storage, created with DSA: 2D textures (the frame's targets),
// 2D arrays, cube maps and cube-map arrays (shadow maps), any number of mip levels, and views
// of one layer or one face as a 2D texture (what a shader samples or a pass attaches).
#pragma once

#include "gl/object.h"
#include "util/pixel_format.h"

#include <string_view>

namespace gbr::gl {

namespace detail {
inline void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
}  // namespace detail

// The GL internal format of a frame-target format.
GLenum glInternalFormat(PixelFormat format);

class Texture : public GlObject<detail::deleteTexture, ObjectKind::Texture> {
public:
    Texture() = default;
    // A 2D texture (GL_TEXTURE_2D).
    static Texture create(std::string_view label, GLenum internal_format, int width, int height,
                          int levels = 1);
    static Texture create(std::string_view label, PixelFormat format, int width, int height) {
        return create(label, glInternalFormat(format), width, height);
    }
    // Any kind: GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_CUBE_MAP or
    // GL_TEXTURE_CUBE_MAP_ARRAY. `layers` are array layers (2D arrays) or cubes (cube arrays);
    // a cube map's width and height must be equal.
    static Texture createOfKind(std::string_view label, GLenum target, GLenum internal_format, int width,
                                int height, int layers, int levels);
    // A 2D view of one layer (2D arrays) or one face (cube maps: face 0..5 is +X -X +Y -Y +Z
    // -Z; cube arrays: 6 x cube + face) of `source`, all its levels: it shares the source's
    // texels, so drawing into or sampling the view is drawing into or sampling that layer.
    static Texture layerView(std::string_view label, const Texture& source, int layer);

    GLenum target() const { return target_; }
    int width() const { return width_; }
    int height() const { return height_; }
    // Layers as GL counts them: 1 for 2D, array layers, 6 per cube.
    int layers() const { return layers_; }
    int levels() const { return levels_; }
    GLenum format() const { return format_; }
    void bind(GLuint unit) const { glBindTextureUnit(unit, id()); }

private:
    Texture(GLuint id, GLenum target, GLenum format, int width, int height, int layers, int levels)
        : GlObject(id), target_(target), format_(format), width_(width), height_(height), layers_(layers),
          levels_(levels) {}
    GLenum target_ = 0;
    GLenum format_ = 0;
    int width_ = 0;
    int height_ = 0;
    int layers_ = 1;
    int levels_ = 1;
};

// The frame's 2D targets are textures of kind GL_TEXTURE_2D (or 2D views of a layer).
using Texture2D = Texture;

}  // namespace gbr::gl
