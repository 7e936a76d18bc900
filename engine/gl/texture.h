// A 2D GL texture with immutable storage, created with DSA.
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

class Texture2D : public GlObject<detail::deleteTexture, ObjectKind::Texture> {
public:
    Texture2D() = default;
    static Texture2D create(std::string_view label, GLenum internal_format, int width, int height,
                            int levels = 1);
    static Texture2D create(std::string_view label, PixelFormat format, int width, int height) {
        return create(label, glInternalFormat(format), width, height);
    }
    int width() const { return width_; }
    int height() const { return height_; }
    GLenum format() const { return format_; }
    void bind(GLuint unit) const { glBindTextureUnit(unit, id()); }

private:
    Texture2D(GLuint id, GLenum format, int width, int height)
        : GlObject(id), format_(format), width_(width), height_(height) {}
    GLenum format_ = 0;
    int width_ = 0;
    int height_ = 0;
};


}  // namespace gbr::gl
