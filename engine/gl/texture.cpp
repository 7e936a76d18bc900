#include "gl/texture.h"

namespace gbr::gl {

namespace {

// Nearest filtering and clamped edges: the frame's targets are read texel for texel.
void setTargetSampling(GLuint id, int levels) {
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace

Texture Texture::create(std::string_view label, GLenum internal_format, int width, int height, int levels) {
    return createOfKind(label, GL_TEXTURE_2D, internal_format, width, height, 1, levels);
}

Texture Texture::createOfKind(std::string_view label, GLenum target, GLenum internal_format, int width,
                              int height, int layers, int levels) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    int gl_layers = 1;
    switch (target) {
        case GL_TEXTURE_2D:
        case GL_TEXTURE_CUBE_MAP:  // six faces from one 2D storage call
            glTextureStorage2D(id, levels, internal_format, width, height);
            gl_layers = target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
            break;
        case GL_TEXTURE_2D_ARRAY:
            glTextureStorage3D(id, levels, internal_format, width, height, layers);
            gl_layers = layers;
            break;
        case GL_TEXTURE_CUBE_MAP_ARRAY:  // depth counts faces: six per cube
            glTextureStorage3D(id, levels, internal_format, width, height, 6 * layers);
            gl_layers = 6 * layers;
            break;
        default: break;  // not a kind gbr makes; the GL error names it
    }
    setTargetSampling(id, levels);
    if (target == GL_TEXTURE_CUBE_MAP || target == GL_TEXTURE_CUBE_MAP_ARRAY)
        glTextureParameteri(id, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    setLabel(GL_TEXTURE, id, label);
    return Texture(id, target, internal_format, width, height, gl_layers, levels);
}

Texture Texture::layerView(std::string_view label, const Texture& source, int layer) {
    GLuint id = 0;
    glGenTextures(1, &id);  // a view needs a name that was never bound: not glCreateTextures
    glTextureView(id, GL_TEXTURE_2D, source.id(), source.format(), 0, GLuint(source.levels()), GLuint(layer), 1);
    setTargetSampling(id, source.levels());
    setLabel(GL_TEXTURE, id, label);
    return Texture(id, GL_TEXTURE_2D, source.format(), source.width(), source.height(), 1, source.levels());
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
