#include "gl/buffer.h"

namespace gbr::gl {

Buffer Buffer::create(std::string_view label, std::size_t bytes, const void* data, bool dynamic) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    // Zero-sized storage is invalid in GL; an empty list still gets a valid 16-byte buffer so
    // that shaders can bind it.
    const std::size_t storage = bytes == 0 ? 16 : bytes;
    glNamedBufferStorage(id, GLsizeiptr(storage), bytes == 0 ? nullptr : data,
                         dynamic ? GL_DYNAMIC_STORAGE_BIT : 0);
    setLabel(GL_BUFFER, id, label);
    return Buffer(id, bytes);
}

void Buffer::update(std::size_t offset, std::size_t bytes, const void* data) const {
    glNamedBufferSubData(id(), GLintptr(offset), GLsizeiptr(bytes), data);
}

}  // namespace gbr::gl
