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

}  // namespace

Result<void> TargetPool::allocate(const PassGraph& graph, int width, int height) {
    // What the frame needs, checked before any allocation.
    std::size_t needed = 0;
    std::vector<std::pair<std::string, const ResourceDesc*>> live;
    for (const std::string& name : graph.allocatedResources()) {
        const ResourceDesc* desc = graph.descriptor(name);
        if (!desc) continue;  // an input: owned elsewhere
        live.emplace_back(name, desc);
        needed += resourceBytes(*desc, width, height);
    }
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

    // Release first what this frame does not use as it is, so peak memory stays at one frame's.
    const bool resized = width != width_ || height != height_;
    bool changed = false;
    for (auto it = entries_.begin(); it != entries_.end();) {
        const auto keep = std::find_if(live.begin(), live.end(), [&](const auto& l) {
            return l.first == it->first && *l.second == it->second.desc;
        });
        const bool is_texture = std::holds_alternative<TextureDesc>(it->second.desc);
        if (keep == live.end() || (resized && is_texture)) {
            it = entries_.erase(it);
            changed = true;
        } else {
            ++it;
        }
    }
    width_ = width;
    height_ = height;
    for (const auto& [name, desc] : live) {
        if (entries_.contains(name)) continue;
        Entry e;
        e.desc = *desc;
        e.bytes = resourceBytes(*desc, width, height);
        if (const auto* t = std::get_if<TextureDesc>(desc)) {
            const int w = std::max(1, int(double(width) * t->scale));
            const int h = std::max(1, int(double(height) * t->scale));
            for (int layer = 0; layer < t->layers; ++layer) {
                const std::string label = t->layers > 1 ? name + "[" + std::to_string(layer) + "]" : name;
                e.textures.push_back(gl::Texture2D::create(label, t->format, w, h));
            }
        } else {
            const auto& b = std::get<BufferDesc>(*desc);
            e.buffer = gl::Buffer::create(name, b.element_bytes * b.count, nullptr, true);
        }
        ++allocations_;
        entries_.emplace(name, std::move(e));
        changed = true;
    }
    if (changed) framebuffers_.clear();  // they may name released textures
    if (glGetError() == GL_OUT_OF_MEMORY)
        return runtimeError("out of GPU memory allocating the " + size + " frame's render targets (" +
                            std::to_string(needed) + " bytes, " + gib(needed) + "); use a smaller --size");
    return {};
}

const TargetPool::Entry& TargetPool::entry(std::string_view name) const {
    const auto it = entries_.find(name);
    if (it == entries_.end())
        throw std::logic_error("target pool: '" + std::string(name) + "' is not allocated this frame");
    return it->second;
}

bool TargetPool::has(std::string_view name) const { return entries_.find(name) != entries_.end(); }

const gl::Texture2D& TargetPool::texture(std::string_view name, int layer) const {
    const Entry& e = entry(name);
    if (layer < 0 || std::size_t(layer) >= e.textures.size())
        throw std::logic_error("target pool: '" + std::string(name) + "' has no texture layer " + std::to_string(layer));
    return e.textures[std::size_t(layer)];
}

int TargetPool::layers(std::string_view name) const { return int(entry(name).textures.size()); }

const gl::Buffer& TargetPool::buffer(std::string_view name) const {
    const Entry& e = entry(name);
    if (!e.buffer) throw std::logic_error("target pool: '" + std::string(name) + "' is not a buffer");
    return e.buffer;
}

Result<const gl::Framebuffer*> TargetPool::framebuffer(const std::vector<std::string>& colors,
                                                       std::string_view depth) {
    std::string key;
    for (const std::string& c : colors) key += c + ",";
    key += "depth=" + std::string(depth);
    if (auto it = framebuffers_.find(key); it != framebuffers_.end()) return &it->second;
    gl::Framebuffer fb = gl::Framebuffer::create(key);
    int index = 0;
    for (const std::string& c : colors)
        for (const gl::Texture2D& t : entry(c).textures) fb.attachColor(index++, t);
    if (!depth.empty()) fb.attachDepth(texture(depth));
    fb.setDrawBuffers(index);
    const std::string what = "'" + key + "' at " + std::to_string(width_) + "x" + std::to_string(height_);
    if (auto ok = fb.checkComplete(what); !ok) return std::unexpected(ok.error());
    return &framebuffers_.emplace(key, std::move(fb)).first->second;
}

std::size_t TargetPool::allocatedBytes() const {
    std::size_t total = 0;
    for (const auto& [name, e] : entries_) total += e.bytes;
    return total;
}

void PassResources::checkDeclared(std::string_view name) const {
    const auto& r = pass_.reads;
    const auto& w = pass_.writes;
    if (std::find(r.begin(), r.end(), name) == r.end() && std::find(w.begin(), w.end(), name) == w.end())
        throw std::logic_error("pass '" + pass_.name + "' uses '" + std::string(name) +
                               "' without declaring it");
}

bool PassResources::has(std::string_view name) const {
    checkDeclared(name);
    return pool_.has(name);
}

const gl::Texture2D& PassResources::texture(std::string_view name, int layer) const {
    checkDeclared(name);
    return pool_.texture(name, layer);
}

int PassResources::layers(std::string_view name) const {
    checkDeclared(name);
    return pool_.layers(name);
}

const gl::Buffer& PassResources::buffer(std::string_view name) const {
    checkDeclared(name);
    return pool_.buffer(name);
}

Result<const gl::Framebuffer*> PassResources::framebuffer(const std::vector<std::string>& colors,
                                                          std::string_view depth) const {
    for (const std::string& c : colors) checkDeclared(c);
    if (!depth.empty()) checkDeclared(depth);
    return pool_.framebuffer(colors, depth);
}

}  // namespace gbr
