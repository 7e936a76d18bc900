// A vertex array object. The vertex layout itself is set up by its owner (passes/).
#pragma once

#include "gl/object.h"

#include <string_view>

namespace gbr::gl {

namespace detail {
inline void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
}  // namespace detail

class VertexArray : public GlObject<detail::deleteVertexArray, ObjectKind::VertexArray> {
public:
    VertexArray() = default;
    static VertexArray create(std::string_view label) {
        GLuint id = 0;
        glCreateVertexArrays(1, &id);
        setLabel(GL_VERTEX_ARRAY, id, label);
        return VertexArray(id);
    }
    void bind() const { glBindVertexArray(id()); }

private:
    explicit VertexArray(GLuint id) : GlObject(id) {}
};

}  // namespace gbr::gl
