#include "passes/target_pool.h"

#include <algorithm>
#include <stdexcept>

namespace gbr {

namespace {

std::string gib(std::size_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f GiB", double(bytes) / double(std::size_t(1) << 30));
    return text;
}

GLenum glTextureTarget(TextureKind kind) {
    switch (kind) {
        case TextureKind::Texture2D: return GL_TEXTURE_2D;
        case TextureKind::Texture2DArray: return GL_TEXTURE_2D_ARRAY;
        case TextureKind::CubeMap: return GL_TEXTURE_CUBE_MAP;
        case TextureKind::CubeMapArray: return GL_TEXTURE_CUBE_MAP_ARRAY;
    }
    return GL_NONE;
}

// The GL implementation's limits for one texture descriptor; empty when it fits.
std::string glLimitProblem(const std::string& name, const TextureDesc& desc, int width, int height) {
    auto limit = [](GLenum which) {
        GLint value = 0;
        glGetIntegerv(which, &value);
        return value;
    };
    const TextureExtent e = textureExtent(desc, width, height);
    const GLint side = limit(desc.isCube() ? GL_MAX_CUBE_MAP_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE);
    const std::string what = "render target '" + name + "' (" + describeResource(desc) + ")";
    if (side > 0 && (e.width > side || e.height > side))
        return what + " is " + std::to_string(e.width) + "x" + std::to_string(e.height) +
               ", more than the GL implementation's largest " + (desc.isCube() ? "cube-map " : "") +
               "texture side (" + std::to_string(side) + ")";
    const GLint layers = limit(GL_MAX_ARRAY_TEXTURE_LAYERS);
    const bool array = desc.kind == TextureKind::Texture2DArray || desc.kind == TextureKind::CubeMapArray;
    if (array && layers > 0 && desc.images() > layers)
        return what + " has " + std::to_string(desc.images()) + " layers, more than the GL implementation's " +
               std::to_string(layers);
    return {};
}

}  // namespace

Result<void> TargetPool::allocate(const PassGraph& graph, int width, int height) {
    // What the frame needs, checked before any allocation: this frame's resources, and the
    // persistent ones kept from earlier frames that this frame does not declare.
    std::vector<std::pair<std::string, const ResourceDesc*>> live;
    for (const std::string& name : graph.allocatedResources())
        if (const ResourceDesc* desc = graph.descriptor(name)) live.emplace_back(name, desc);  // else an input
    const bool resized = width != width_ || height != height_;
    auto keeps = [&](const std::string& name, const Entry& e) {
        const auto l = std::find_if(live.begin(), live.end(), [&](const auto& x) { return x.first == name; });
        if (l == live.end()) return isPersistent(e.desc);  // an owner's cache, not this frame's
        return *l->second == e.desc && !(resized && isFrameRelative(e.desc));
    };
    std::size_t needed = 0;
    for (const auto& [name, desc] : live) needed += resourceBytes(*desc, width, height);
    for (const auto& [name, e] : entries_)
        if (std::none_of(live.begin(), live.end(), [&](const auto& x) { return x.first == name; }) && keeps(name, e))
            needed += e.bytes;
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (needed > kMaxFrameTargetBytes)
        return runtimeError("a " + size + " frame needs " + std::to_string(needed) + " bytes (" + gib(needed) +
                            ") of render targets, more than gbr allows (" + gib(kMaxFrameTargetBytes) +
                            "); use a smaller --size");
    GLint max_side = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_side);
    if (max_side > 0 && (width > max_side || height > max_side))
        return runtimeError("image size " + size + " exceeds the GL implementation's largest texture side (" +
                            std::to_string(max_side) + ")");
    for (const auto& [name, desc] : live)
        if (const auto* t = std::get_if<TextureDesc>(desc))
            if (const std::string problem = glLimitProblem(name, *t, width, height); !problem.empty())
                return runtimeError(problem);

    // Release first what this frame does not use as it is, so peak memory stays at one frame's.
    bool changed = false;
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (keeps(it->first, it->second)) {
            ++it;
        } else {
            it = entries_.erase(it);
            changed = true;
        }
    }
    width_ = width;
    height_ = height;
    for (const auto& [name, desc] : live) {
        if (entries_.contains(name)) continue;
        entries_.emplace(name, make(name, *desc, width, height));
        ++allocations_;
        changed = true;
    }
    if (changed) framebuffers_.clear();  // they may name released textures
    if (glGetError() == GL_OUT_OF_MEMORY)
        return runtimeError("out of GPU memory allocating the " + size + " frame's render targets (" +
                            std::to_string(needed) + " bytes, " + gib(needed) + "); use a smaller --size");
    return {};
}

TargetPool::Entry TargetPool::make(const std::string& name, const ResourceDesc& desc, int width, int height) {
    Entry e;
    e.desc = desc;
    e.bytes = resourceBytes(desc, width, height);
    if (const auto* t = std::get_if<TextureDesc>(&desc)) {
        const TextureExtent size = textureExtent(*t, width, height);
        e.texture = gl::Texture::createOfKind(name, glTextureTarget(t->kind), gl::glInternalFormat(t->format),
                                              size.width, size.height, t->layers, t->levels);
        if (t->kind != TextureKind::Texture2D)
            for (int image = 0; image < t->images(); ++image)
                e.image_views.push_back(
                    gl::Texture::layerView(name + "[" + std::to_string(image) + "]", e.texture, image));
    } else {
        const auto& b = std::get<BufferDesc>(desc);
        e.buffer = gl::Buffer::create(name, b.element_bytes * b.count, nullptr, true);
    }
    return e;
}

const TargetPool::Entry& TargetPool::entry(std::string_view name) const {
    const auto it = entries_.find(name);
    if (it == entries_.end())
        throw std::logic_error("target pool: '" + std::string(name) + "' is not allocated this frame");
    return it->second;
}

bool TargetPool::has(std::string_view name) const { return entries_.find(name) != entries_.end(); }

const gl::Texture& TargetPool::texture(std::string_view name, int layer) const {
    const Entry& e = entry(name);
    if (e.image_views.empty() && layer == 0 && e.texture) return e.texture;
    if (layer < 0 || std::size_t(layer) >= e.image_views.size())
        throw std::logic_error("target pool: '" + std::string(name) + "' has no texture layer " + std::to_string(layer));
    return e.image_views[std::size_t(layer)];
}

const gl::Texture& TargetPool::wholeTexture(std::string_view name) const {
    const Entry& e = entry(name);
    if (!e.texture) throw std::logic_error("target pool: '" + std::string(name) + "' is not a texture");
    return e.texture;
}

int TargetPool::layers(std::string_view name) const {
    const Entry& e = entry(name);
    return e.image_views.empty() ? (e.texture ? 1 : 0) : int(e.image_views.size());
}

const gl::Buffer& TargetPool::buffer(std::string_view name) const {
    const Entry& e = entry(name);
    if (!e.buffer) throw std::logic_error("target pool: '" + std::string(name) + "' is not a buffer");
    return e.buffer;
}

Result<const gl::Framebuffer*> TargetPool::framebuffer(const std::vector<AttachmentRef>& colors,
                                                       const AttachmentRef& depth) {
    auto keyOf = [](const AttachmentRef& a) {
        return a.name + (a.layer >= 0 ? "[" + std::to_string(a.layer) + "]" : "") +
               (a.level > 0 ? "@" + std::to_string(a.level) : "");
    };
    std::string key;
    for (const AttachmentRef& c : colors) key += keyOf(c) + ",";
    key += "depth=" + (depth.name.empty() ? std::string() : keyOf(depth));
    if (auto it = framebuffers_.find(key); it != framebuffers_.end()) return &it->second;
    gl::Framebuffer fb = gl::Framebuffer::create(key);
    int index = 0;
    for (const AttachmentRef& c : colors) {
        if (c.layer >= 0) {
            fb.attachColor(index++, texture(c.name, c.layer), c.level);
            continue;
        }
        for (int image = 0; image < layers(c.name); ++image) fb.attachColor(index++, texture(c.name, image), c.level);
    }
    if (!depth.name.empty()) fb.attachDepth(texture(depth.name, std::max(0, depth.layer)), depth.level);
    fb.setDrawBuffers(index);
    const std::string what = "'" + key + "' at " + std::to_string(width_) + "x" + std::to_string(height_);
    if (auto ok = fb.checkComplete(what); !ok) return std::unexpected(ok.error());
    return &framebuffers_.emplace(key, std::move(fb)).first->second;
}

bool TargetPool::contentsValid(std::string_view name) const {
    const auto it = entries_.find(name);
    return it != entries_.end() && it->second.contents_valid;
}

void TargetPool::markStale(std::string_view name) {
    if (const auto it = entries_.find(name); it != entries_.end()) it->second.contents_valid = false;
}

void TargetPool::markWritten(std::string_view name) {
    if (const auto it = entries_.find(name); it != entries_.end() && isPersistent(it->second.desc))
        it->second.contents_valid = true;
}

void TargetPool::importTable(std::string name, const gl::BufferTexture& table) {
    imports_[std::move(name)] = Import{&table, nullptr};
}

void TargetPool::importTable(std::string name, gl::BufferTexture& table) {
    imports_[std::move(name)] = Import{&table, &table};
}

const gl::BufferTexture& TargetPool::table(std::string_view name) const {
    const auto it = imports_.find(name);
    if (it == imports_.end()) throw std::logic_error("no imported table '" + std::string(name) + "'");
    return *it->second.table;
}

gl::BufferTexture& TargetPool::writableTable(std::string_view name) const {
    const auto it = imports_.find(name);
    if (it == imports_.end() || !it->second.writable)
        throw std::logic_error("no writable imported table '" + std::string(name) + "'");
    return *it->second.writable;
}

std::size_t TargetPool::allocatedBytes() const {
    std::size_t total = 0;
    for (const auto& [name, e] : entries_) total += e.bytes;
    return total;
}

std::string PassResources::declared(std::string_view name) const {
    const auto& r = pass_.reads;
    const auto& w = pass_.writes;
    if (std::find(r.begin(), r.end(), name) == r.end() && std::find(w.begin(), w.end(), name) == w.end())
        throw std::logic_error("pass '" + pass_.name + "' uses '" + std::string(name) +
                               "' without declaring it");
    return graph_ ? graph_->physicalName(name) : std::string(name);
}

bool PassResources::writes(std::string_view name) const {
    const auto& w = pass_.writes;
    return std::find(w.begin(), w.end(), name) != w.end();
}

bool PassResources::has(std::string_view name) const { return pool_.has(declared(name)); }

bool PassResources::declaresPhysical(std::string_view physical) const {
    const auto matches = [&](const std::string& name) {
        return (graph_ ? graph_->physicalName(name) : name) == physical;
    };
    return std::any_of(pass_.reads.begin(), pass_.reads.end(), matches) ||
           std::any_of(pass_.writes.begin(), pass_.writes.end(), matches);
}

const gl::BufferTexture& PassResources::table(std::string_view name) const { return pool_.table(declared(name)); }

const gl::BufferTexture& PassResources::tableNamed(std::string_view physical) const {
    if (!declaresPhysical(physical))
        throw std::logic_error("pass '" + pass_.name + "' uses '" + std::string(physical) +
                               "' without declaring it");
    return pool_.table(physical);
}

gl::BufferTexture& PassResources::writableTable(std::string_view name) const {
    const std::string physical = declared(name);
    if (!writes(name))
        throw std::logic_error("pass '" + pass_.name + "' writes '" + std::string(name) +
                               "' without declaring the write");
    return pool_.writableTable(physical);
}

const gl::Texture& PassResources::texture(std::string_view name, int layer) const {
    return pool_.texture(declared(name), layer);
}

const gl::Texture& PassResources::wholeTexture(std::string_view name) const {
    return pool_.wholeTexture(declared(name));
}

bool PassResources::contentsValid(std::string_view name) const { return pool_.contentsValid(declared(name)); }

int PassResources::layers(std::string_view name) const { return pool_.layers(declared(name)); }

const gl::Buffer& PassResources::buffer(std::string_view name) const { return pool_.buffer(declared(name)); }

Result<const gl::Framebuffer*> PassResources::framebuffer(const std::vector<std::string>& colors,
                                                          std::string_view depth) const {
    std::vector<AttachmentRef> refs;
    for (const std::string& c : colors) refs.emplace_back(c);
    return framebuffer(refs, AttachmentRef(std::string(depth)));
}

Result<const gl::Framebuffer*> PassResources::framebuffer(const std::vector<AttachmentRef>& colors,
                                                          const AttachmentRef& depth) const {
    std::vector<AttachmentRef> physical;
    for (const AttachmentRef& c : colors) physical.emplace_back(declared(c.name), c.layer, c.level);
    const AttachmentRef physical_depth(depth.name.empty() ? std::string() : declared(depth.name), depth.layer,
                                       depth.level);
    return pool_.framebuffer(physical, physical_depth);
}

}  // namespace gbr
