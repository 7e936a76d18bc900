// A buffer that shaders read as a texture (samplerBuffer or usamplerBuffer, texelFetch): how
// gbr hands read-only tables (lights, materials, light lists) to its shaders. On llvmpipe a
// texel fetch from a per-pixel index is a vector gather, where a storage-buffer load is a loop
// over the SIMD lanes with a branch per lane and component (docs/light-culling.md, "The
// shaders' reach test").
#pragma once

#include "gl/buffer.h"
#include "gl/texture.h"

#include <cstddef>
#include <string_view>

namespace gbr::gl {

class BufferTexture {
public:
    BufferTexture() = default;
    // Dynamic storage of `bytes` bytes (at least one texel), read as texels of
    // `internal_format` (GL_RGBA32F, GL_RG32UI, GL_R32UI, ...).
    static BufferTexture create(std::string_view label, GLenum internal_format, std::size_t bytes);
    // Grows (never shrinks) to hold `bytes`, then writes them at offset 0.
    void upload(std::string_view label, GLenum internal_format, const void* data, std::size_t bytes);
    std::size_t size() const { return buffer_.size(); }
    void bind(GLuint unit) const { glBindTextureUnit(unit, texture_.id()); }
    explicit operator bool() const { return bool(texture_); }

private:
    Buffer buffer_;
    GlObject<detail::deleteTexture, ObjectKind::Texture> texture_;
};

// GL_MAX_TEXTURE_BUFFER_SIZE: the most texels one buffer texture may address (GL 4.5
// guarantees 65536; llvmpipe and desktop GPUs give 2^27 or more).
std::size_t maxBufferTextureTexels();

}  // namespace gbr::gl
