// A framebuffer object over textures owned elsewhere (the G-buffer, the HDR target).
#pragma once

#include "gl/object.h"
#include "gl/texture.h"
#include "util/error.h"

#include <initializer_list>
#include <string>
#include <string_view>

namespace gbr::gl {

namespace detail {
inline void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
}  // namespace detail

class Framebuffer : public GlObject<detail::deleteFramebuffer, ObjectKind::Framebuffer> {
public:
    Framebuffer() = default;
    static Framebuffer create(std::string_view label);
    // Level `level` of a 2D texture (or of a 2D view of a layer).
    void attachColor(int index, const Texture& texture, int level = 0) const;
    void attachDepth(const Texture& texture, int level = 0) const;
    // One layer of a 2D array, one face of a cube map (0..5: +X -X +Y -Y +Z -Z) or one face
    // of a cube array (6 x cube + face), at `level`: what a shadow pass draws into.
    void attachColorLayer(int index, const Texture& texture, int layer, int level = 0) const;
    void attachDepthLayer(const Texture& texture, int layer, int level = 0) const;
    // Sets draw buffers 0..count-1 to the colour attachments of the same index.
    void setDrawBuffers(int count) const;
    // Draw buffer i goes to colour attachment i where used[i], to nothing elsewhere.
    void setDrawBuffers(std::initializer_list<bool> used) const;
    // A readable error naming the framebuffer when it is not complete.
    Result<void> checkComplete(std::string_view label) const;
    void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, id()); }

private:
    explicit Framebuffer(GLuint id) : GlObject(id) {}
};

}  // namespace gbr::gl
