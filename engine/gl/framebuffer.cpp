#include "gl/framebuffer.h"

#include <vector>

namespace gbr::gl {

Framebuffer Framebuffer::create(std::string_view label) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    setLabel(GL_FRAMEBUFFER, id, label);
    return Framebuffer(id);
}

void Framebuffer::attachColor(int index, const Texture& texture, int level) const {
    glNamedFramebufferTexture(id(), GL_COLOR_ATTACHMENT0 + GLenum(index), texture.id(), level);
}

void Framebuffer::attachDepth(const Texture& texture, int level) const {
    glNamedFramebufferTexture(id(), GL_DEPTH_ATTACHMENT, texture.id(), level);
}

void Framebuffer::attachColorLayer(int index, const Texture& texture, int layer, int level) const {
    glNamedFramebufferTextureLayer(id(), GL_COLOR_ATTACHMENT0 + GLenum(index), texture.id(), level, layer);
}

void Framebuffer::attachDepthLayer(const Texture& texture, int layer, int level) const {
    glNamedFramebufferTextureLayer(id(), GL_DEPTH_ATTACHMENT, texture.id(), level, layer);
}

void Framebuffer::setDrawBuffers(int count) const {
    std::vector<GLenum> buffers;
    for (int i = 0; i < count; ++i) buffers.push_back(GL_COLOR_ATTACHMENT0 + GLenum(i));
    if (count == 0) buffers.push_back(GL_NONE);
    glNamedFramebufferDrawBuffers(id(), GLsizei(buffers.size()), buffers.data());
}

void Framebuffer::setDrawBuffers(std::initializer_list<bool> used) const {
    std::vector<GLenum> buffers;
    GLenum i = 0;
    for (bool u : used) buffers.push_back(u ? GL_COLOR_ATTACHMENT0 + i++ : (++i, GL_NONE));
    glNamedFramebufferDrawBuffers(id(), GLsizei(buffers.size()), buffers.data());
}

static const char* statusName(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "an attachment is incomplete";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "it has no attachment";
        case GL_FRAMEBUFFER_UNSUPPORTED: return "its combination of formats is unsupported";
        case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "attachments differ in samples";
        default: return "unknown status";
    }
}

Result<void> Framebuffer::checkComplete(std::string_view label) const {
    const GLenum status = glCheckNamedFramebufferStatus(id(), GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return {};
    return runtimeError("framebuffer '" + std::string(label) + "' is incomplete: " +
                        statusName(status));
}

}  // namespace gbr::gl
