#include "gl/texture.h"

namespace gbr::gl {

Texture2D Texture2D::create(std::string_view label, GLenum internal_format, int width, int height,
                            int levels) {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, levels, internal_format, width, height);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    setLabel(GL_TEXTURE, id, label);
    return Texture2D(id, internal_format, width, height);
}

GLenum glInternalFormat(PixelFormat format) {
    switch (format) {
        case PixelFormat::RGBA32F: return GL_RGBA32F;
        case PixelFormat::RGBA16F: return GL_RGBA16F;
        case PixelFormat::RGBA8: return GL_RGBA8;
        case PixelFormat::RGB10A2: return GL_RGB10_A2;
        case PixelFormat::RG16: return GL_RG16;
        case PixelFormat::RG16Snorm: return GL_RG16_SNORM;
        case PixelFormat::RG32UI: return GL_RG32UI;
        case PixelFormat::RGBA16UI: return GL_RGBA16UI;
        case PixelFormat::RGBA8UI: return GL_RGBA8UI;
        case PixelFormat::R32UI: return GL_R32UI;
        case PixelFormat::R32F: return GL_R32F;
        case PixelFormat::Depth32F: return GL_DEPTH_COMPONENT32F;
    }
    return GL_NONE;
}

}  // namespace gbr::gl
