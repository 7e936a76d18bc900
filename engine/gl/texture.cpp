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

const char* formatName(GLenum f) {
    switch (f) {
        case GL_RGBA32F: return "RGBA32F";
        case GL_RGBA16F: return "RGBA16F";
        case GL_RGBA8: return "RGBA8";
        case GL_SRGB8_ALPHA8: return "SRGB8_ALPHA8";
        case GL_RG16: return "RG16";
        case GL_RG16_SNORM: return "RG16_SNORM";
        case GL_RG32UI: return "RG32UI";
        case GL_R32F: return "R32F";
        case GL_DEPTH_COMPONENT32F: return "DEPTH32F";
        default: return "?";
    }
}

int bytesPerPixel(GLenum f) {
    switch (f) {
        case GL_RGBA32F: return 16;
        case GL_RGBA16F: return 8;
        case GL_RG32UI: return 8;
        case GL_RGBA8: case GL_SRGB8_ALPHA8: case GL_RG16: case GL_RG16_SNORM: case GL_R32F:
        case GL_DEPTH_COMPONENT32F: return 4;
        default: return 0;
    }
}

}  // namespace gbr::gl
