#include "gl/buffer_texture.h"

#include <algorithm>

namespace gbr::gl {

BufferTexture BufferTexture::create(std::string_view label, GLenum internal_format, std::size_t bytes) {
    BufferTexture t;
    t.buffer_ = Buffer::create(label, std::max<std::size_t>(bytes, 16), nullptr, true);
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &id);
    t.texture_ = GlObject<detail::deleteTexture, ObjectKind::Texture>(id);
    glTextureBuffer(id, internal_format, t.buffer_.id());
    setLabel(GL_TEXTURE, id, label);
    return t;
}

void BufferTexture::upload(std::string_view label, GLenum internal_format, const void* data, std::size_t bytes) {
    if (!*this || size() < bytes) *this = create(label, internal_format, bytes + bytes / 2);
    if (bytes > 0) buffer_.update(0, bytes, data);
}

std::size_t maxBufferTextureTexels() {
    GLint texels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    return std::size_t(std::max(texels, 0));
}

}  // namespace gbr::gl
