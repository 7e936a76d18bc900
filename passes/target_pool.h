// The GL side of the frame graph: the textures and buffers of a frame's live resources,
// allocated from descriptors and kept across frames. A frame of the same size and the same
// graph allocates nothing. A transient resource that is no longer live, or whose descriptor
// changed, or whose size follows the frame's when the frame was resized, is released before
// anything new is made; a persistent one (a shadow map) survives resizes and frames that do
// not declare it, with its texels, until a frame declares it otherwise or its owner marks it
// stale. Framebuffers over pooled targets are cached with them.
#pragma once

#include "frame/pass_graph.h"
#include "gl/buffer.h"
#include "gl/buffer_texture.h"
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

// One colour or depth attachment: a resource, and which of its 2D images (a layer of an
// array, a face of a cube: TextureDesc::images()) at which mip level; layer -1 attaches every
// image in order to consecutive colour attachments (the dump's terms).
struct AttachmentRef {
    std::string name;
    int layer = -1;
    int level = 0;
    explicit AttachmentRef(std::string n, int l = -1, int lv = 0) : name(std::move(n)), layer(l), level(lv) {}
};

class TargetPool {
public:
    // Makes every resource `graph` allocates exist at width x height, and
    // releases the pool's others. Errors name the frame size and the bytes it needs.
    Result<void> allocate(const PassGraph& graph, int width, int height);

    bool has(std::string_view name) const;
    // A 2D texture: of a 2D resource, itself (layer 0); of an array or cube, a 2D view of
    // image `layer` (TextureDesc::images()).
    const gl::Texture& texture(std::string_view name, int layer = 0) const;
    // The whole texture of any kind (a shader samples a 2D array or cube through it).
    const gl::Texture& wholeTexture(std::string_view name) const;
    int layers(std::string_view name) const;  // its 2D images: 1, array layers, 6 per cube
    const gl::Buffer& buffer(std::string_view name) const;

    // A framebuffer whose colour attachments are `colors` in order (every image of a
    // multi-image resource where its layer is -1) and whose depth is `depth` (empty name:
    // none); all draw buffers enabled.
    Result<const gl::Framebuffer*> framebuffer(const std::vector<AttachmentRef>& colors, const AttachmentRef& depth);

    // Imported resources: GL objects that live outside the pool and across frames (the
    // frame's light table and reach spheres, the scene's material table, the growable light
    // lists), named like the graph's inputs so that passes reach them through PassResources
    // and the declared-access check covers them as it covers the G-buffer. A const import can
    // only be read; a mutable one may be rewritten by a pass that declares writing it (a
    // modification). The renderer imports them before each frame; the pool does not own them.
    void importTable(std::string name, const gl::BufferTexture& table);
    void importTable(std::string name, gl::BufferTexture& table);
    const gl::BufferTexture& table(std::string_view name) const;
    gl::BufferTexture& writableTable(std::string_view name) const;

    // Persistent resources: whether the texels were written by an earlier frame (a pass that
    // declared the write ran) and not marked stale since; the owner marks them stale when
    // what they show changed (a light moved). Both are false/no-ops for unknown names.
    bool contentsValid(std::string_view name) const;
    void markStale(std::string_view name);
    // After a pass that writes `name` ran: a persistent resource holds valid contents now.
    void markWritten(std::string_view name);

    std::size_t allocatedBytes() const;     // what the pool holds now
    std::size_t allocationCount() const { return allocations_; }  // GL allocations ever made
    int width() const { return width_; }
    int height() const { return height_; }

private:
    struct Entry {
        ResourceDesc desc;
        gl::Texture texture;                 // the resource, of its kind
        std::vector<gl::Texture> image_views;  // arrays and cubes: a 2D view per image
        gl::Buffer buffer;
        std::size_t bytes = 0;
        bool contents_valid = false;  // persistent: written by a frame, not marked stale since
    };
    const Entry& entry(std::string_view name) const;
    static Entry make(const std::string& name, const ResourceDesc& desc, int width, int height);

    std::map<std::string, Entry, std::less<>> entries_;
    std::map<std::string, gl::Framebuffer> framebuffers_;
    struct Import {
        const gl::BufferTexture* table = nullptr;
        gl::BufferTexture* writable = nullptr;  // null for a const import
    };
    std::map<std::string, Import, std::less<>> imports_;
    int width_ = 0;
    int height_ = 0;
    std::size_t allocations_ = 0;
};

// What one pass's execute sees: the pool, restricted to the resources the pass declared (a
// pass touching anything else is a programmer error and throws std::logic_error). A version
// of a resource (ResourceModification) names the resource's texels; `graph` resolves it.
class PassResources {
public:
    PassResources(TargetPool& pool, const PassDeclaration& pass, const PassGraph* graph = nullptr)
        : pool_(pool), pass_(pass), graph_(graph) {}

    // Whether the resource is allocated this frame (a declared write may be culled).
    bool has(std::string_view name) const;
    // Whether the pass declared a read or write of `physical` or of a version of it.
    bool declaresPhysical(std::string_view physical) const;
    const gl::Texture& texture(std::string_view name, int layer = 0) const;
    const gl::Texture& wholeTexture(std::string_view name) const;
    int layers(std::string_view name) const;
    const gl::Buffer& buffer(std::string_view name) const;
    // An imported table the pass declared reading (or writing); writableTable needs a
    // declared write. Binding it for the pass's shaders: table(name).bind(unit).
    const gl::BufferTexture& table(std::string_view name) const;
    gl::BufferTexture& writableTable(std::string_view name) const;
    // The imported table `physical` itself, when the pass declared it or a version of it.
    const gl::BufferTexture& tableNamed(std::string_view physical) const;
    Result<const gl::Framebuffer*> framebuffer(const std::vector<std::string>& colors,
                                               std::string_view depth = {}) const;
    Result<const gl::Framebuffer*> framebuffer(const std::vector<AttachmentRef>& colors,
                                               const AttachmentRef& depth) const;
    // Persistent resources the pass declared: see TargetPool::contentsValid.
    bool contentsValid(std::string_view name) const;
    int width() const { return pool_.width(); }
    int height() const { return pool_.height(); }

private:
    // The pooled resource behind a declared name; throws when the pass did not declare it.
    std::string declared(std::string_view name) const;
    bool writes(std::string_view name) const;
    TargetPool& pool_;
    const PassDeclaration& pass_;
    const PassGraph* graph_;
};

}  // namespace gbr
