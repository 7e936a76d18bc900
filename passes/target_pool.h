// The GL side of the frame graph: the textures and buffers of a frame's live resources,
// allocated from descriptors and kept across frames. A frame of the same size and the same
// graph allocates nothing; a resource that is no longer live, or whose descriptor or the
// frame size changed, is released before anything new is made. Framebuffers over pooled
// targets are cached with them.
#pragma once

#include "frame/pass_graph.h"
#include "gl/buffer.h"
#include "gl/framebuffer.h"
#include "gl/texture.h"
#include "util/error.h"

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gbr {

// A frame's targets may take at most this many bytes (SPEC 11: running out of memory is a
// clear error, not a crash); checked before anything is allocated.
inline constexpr std::size_t kMaxFrameTargetBytes = std::size_t(12) << 30;

class TargetPool {
public:
    // Makes every resource `graph` allocates exist at width x height, and
    // releases the pool's others. Errors name the frame size and the bytes it needs.
    Result<void> allocate(const PassGraph& graph, int width, int height);

    bool has(std::string_view name) const;
    const gl::Texture2D& texture(std::string_view name, int layer = 0) const;
    int layers(std::string_view name) const;
    const gl::Buffer& buffer(std::string_view name) const;

    // A framebuffer whose colour attachment i is colors[i] (layers of a multi-layer resource
    // in order) and whose depth is `depth` (empty: none); all draw buffers enabled.
    Result<const gl::Framebuffer*> framebuffer(const std::vector<std::string>& colors, std::string_view depth);

    std::size_t allocatedBytes() const;     // what the pool holds now
    std::size_t allocationCount() const { return allocations_; }  // GL allocations ever made
    int width() const { return width_; }
    int height() const { return height_; }

private:
    struct Entry {
        ResourceDesc desc;
        std::vector<gl::Texture2D> textures;
        gl::Buffer buffer;
        std::size_t bytes = 0;
    };
    const Entry& entry(std::string_view name) const;

    std::map<std::string, Entry, std::less<>> entries_;
    std::map<std::string, gl::Framebuffer> framebuffers_;
    int width_ = 0;
    int height_ = 0;
    std::size_t allocations_ = 0;
};

// What one pass's execute sees: the pool, restricted to the resources the pass declared (a
// pass touching anything else is a programmer error and throws std::logic_error).
class PassResources {
public:
    PassResources(TargetPool& pool, const PassDeclaration& pass) : pool_(pool), pass_(pass) {}

    // Whether the resource is allocated this frame (a declared write may be culled).
    bool has(std::string_view name) const;
    const gl::Texture2D& texture(std::string_view name, int layer = 0) const;
    int layers(std::string_view name) const;
    const gl::Buffer& buffer(std::string_view name) const;
    Result<const gl::Framebuffer*> framebuffer(const std::vector<std::string>& colors,
                                               std::string_view depth = {}) const;
    int width() const { return pool_.width(); }
    int height() const { return pool_.height(); }

private:
    void checkDeclared(std::string_view name) const;
    TargetPool& pool_;
    const PassDeclaration& pass_;
};

}  // namespace gbr
