// A GL buffer object (vertex, index, uniform or storage data), created with DSA.
#pragma once

#include "gl/object.h"

#include <cstddef>
#include <span>
#include <string_view>

namespace gbr::gl {

namespace detail {
inline void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
}  // namespace detail

class Buffer : public GlObject<detail::deleteBuffer, ObjectKind::Buffer> {
public:
    Buffer() = default;
    // Immutable storage of `bytes` bytes, initialised from `data` (may be null). Dynamic
    // storage allows later update().
    static Buffer create(std::string_view label, std::size_t bytes, const void* data,
                         bool dynamic = false);
    template <class T>
    static Buffer fromSpan(std::string_view label, std::span<const T> data, bool dynamic = false) {
        return create(label, data.size_bytes(), data.data(), dynamic);
    }
    void update(std::size_t offset, std::size_t bytes, const void* data) const;
    std::size_t size() const { return size_; }

    void bindBase(GLenum target, GLuint binding) const { glBindBufferBase(target, binding, id()); }

private:
    explicit Buffer(GLuint id, std::size_t size) : GlObject(id), size_(size) {}
    std::size_t size_ = 0;
};

}  // namespace gbr::gl
