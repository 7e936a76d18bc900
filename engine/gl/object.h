// Move-only ownership of one GL object name (GUIDE rule 4). Each GL object kind is a small
// class over GlObject with its own header; no raw GLuint crosses a module boundary except
// through `id()` inside engine/gl and passes/.
#pragma once

#include "gl/gl.h"

#include <atomic>
#include <string_view>
#include <utility>

namespace gbr::gl {

using Deleter = void (*)(GLuint);

// Live GL objects per kind, counted by the RAII types (sokol's rule: a test proves that
// shutdown releases everything and that frames do not grow the count).
enum class ObjectKind { Buffer, Texture, Framebuffer, Program, VertexArray, Count };
std::atomic<long>& liveObjectCounter(ObjectKind kind);
inline long liveObjects(ObjectKind kind) { return liveObjectCounter(kind).load(); }
long liveObjectsTotal();
const char* objectKindName(ObjectKind kind);

template <Deleter Delete, ObjectKind Kind>
class GlObject {
public:
    GlObject() = default;  // "no-create" state: usable without a context, owns nothing
    explicit GlObject(GLuint id) : id_(id) {
        if (id_) ++liveObjectCounter(Kind);
    }
    ~GlObject() { reset(); }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    GLuint release() {  // hand a name to foreign code, which then owns it
        if (id_) --liveObjectCounter(Kind);
        return std::exchange(id_, 0);
    }
    void reset() {
        if (id_) {
            Delete(id_);
            --liveObjectCounter(Kind);
        }
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

// Attaches a KHR_debug label, shown by debuggers and in debug messages (GUIDE rule 4).
inline void setLabel(GLenum identifier, GLuint id, std::string_view label) {
    if (id) glObjectLabel(identifier, id, GLsizei(label.size()), label.data());
}

}  // namespace gbr::gl
