#include "frame/pass_graph.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace gbr {

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

Result<void> declarationError(const std::string& pass, const std::string& problem) {
    return runtimeError("internal: frame graph: pass '" + pass + "': " + problem);
}

}  // namespace

const char* textureKindName(TextureKind kind) {
    switch (kind) {
        case TextureKind::Texture2D: return "2D";
        case TextureKind::Texture2DArray: return "2D array";
        case TextureKind::CubeMap: return "cube";
        case TextureKind::CubeMapArray: return "cube array";
    }
    return "?";
}

TextureExtent textureExtent(const TextureDesc& desc, int frame_width, int frame_height) {
    if (!desc.frameRelative()) return {desc.width, desc.height};
    return {int(std::max(1.0, double(frame_width) * desc.scale)), int(std::max(1.0, double(frame_height) * desc.scale))};
}

std::string textureDescProblem(const TextureDesc& desc) {
    if (!desc.frameRelative() && (desc.width < 1 || desc.height < 1)) return "a size below 1 texel";
    if (desc.frameRelative() && !(desc.scale > 0.0)) return "a frame scale that is not positive";
    if (desc.layers < 1) return "fewer than one layer";
    if (desc.layers > 1 && (desc.kind == TextureKind::Texture2D || desc.kind == TextureKind::CubeMap))
        return std::to_string(desc.layers) + " layers on a " + textureKindName(desc.kind) +
               " texture (use an array kind)";
    if (desc.isCube() && (desc.frameRelative() || desc.width != desc.height))
        return "a cube map that is not square (cube faces need an absolute width = height)";
    if (desc.levels < 1) return "fewer than one mip level";
    if (!desc.frameRelative()) {
        int full_chain = 1;  // levels until the larger side halves to 1
        for (int side = std::max(desc.width, desc.height); side > 1; side /= 2) ++full_chain;
        if (desc.levels > full_chain)
            return std::to_string(desc.levels) + " mip levels where " + std::to_string(desc.width) + "x" +
                   std::to_string(desc.height) + " has " + std::to_string(full_chain);
    }
    return {};
}

std::size_t resourceBytes(const ResourceDesc& desc, int width, int height) {
    if (const auto* t = std::get_if<TextureDesc>(&desc)) {
        const TextureExtent e = textureExtent(*t, width, height);
        std::size_t texels = 0;  // per image, over the mip chain
        for (int level = 0; level < t->levels; ++level)
            texels += std::size_t(std::max(1, e.width >> level)) * std::size_t(std::max(1, e.height >> level));
        return texels * std::size_t(pixelFormatBytes(t->format)) * std::size_t(t->images());
    }
    const auto& b = std::get<BufferDesc>(desc);
    return b.element_bytes * b.count;
}

std::string describeResource(const ResourceDesc& desc) {
    if (const auto* t = std::get_if<TextureDesc>(&desc)) {
        std::string out = pixelFormatName(t->format);
        if (!t->frameRelative()) out = std::to_string(t->width) + "x" + std::to_string(t->height) + " " + out;
        if (t->kind == TextureKind::Texture2DArray) out = "2D array of " + std::to_string(t->layers) + " x " + out;
        if (t->kind == TextureKind::CubeMap) out = "cube " + out;
        if (t->kind == TextureKind::CubeMapArray) out = "cube array of " + std::to_string(t->layers) + " x " + out;
        if (t->frameRelative() && t->scale != 1.0) out += " at " + std::to_string(t->scale) + "x";
        if (t->levels > 1) out += ", " + std::to_string(t->levels) + " levels";
        if (t->lifetime == Lifetime::Persistent) out += ", persistent";
        return out;
    }
    const auto& b = std::get<BufferDesc>(desc);
    return "buffer " + std::to_string(b.count) + " x " + std::to_string(b.element_bytes) + " B" +
           (b.lifetime == Lifetime::Persistent ? ", persistent" : "");
}

bool isFrameRelative(const ResourceDesc& desc) {
    const auto* t = std::get_if<TextureDesc>(&desc);
    return t && t->frameRelative();
}

bool isPersistent(const ResourceDesc& desc) {
    if (const auto* t = std::get_if<TextureDesc>(&desc)) return t->lifetime == Lifetime::Persistent;
    return std::get<BufferDesc>(desc).lifetime == Lifetime::Persistent;
}

void PassGraph::addInput(std::string resource, bool available, std::string why_not) {
    inputs_.push_back({std::move(resource), available, std::move(why_not)});
}

void PassGraph::addPass(PassDeclaration declaration) {
    passes_.push_back({std::move(declaration), {}, false});
}

void PassGraph::addOutput(std::string resource) { outputs_.push_back(std::move(resource)); }

bool PassGraph::runs(std::string_view pass) const {
    for (const GraphPass& p : passes_)
        if (p.declaration.name == pass) return p.runs;
    throw std::logic_error("frame graph: unknown pass '" + std::string(pass) + "'");
}

bool PassGraph::live(std::string_view resource) const {
    return std::find(live_.begin(), live_.end(), resource) != live_.end();
}

const ResourceDesc* PassGraph::descriptor(std::string_view resource) const {
    const ResourceDesc* declared = nullptr;  // of a creator that does not run
    for (const GraphPass& p : passes_)
        for (const ResourceCreation& c : p.declaration.creates)
            if (c.name == resource) {
                if (p.runs) return &c.desc;
                if (!declared) declared = &c.desc;
            }
    return declared;
}

Result<void> PassGraph::compile() {
    // The declaration itself: every name resolves, nothing is created twice.
    // A resource may have alternative creators (the G-buffer's depth or forward's own), of
    // which at most one may be enabled.
    std::set<std::string> pass_names, declared, created, created_enabled;
    for (const Input& in : inputs_) {
        declared.insert(in.name);
        created.insert(in.name);  // an input exists from the start; a pass may update it
    }
    for (const GraphPass& p : passes_) {
        const PassDeclaration& d = p.declaration;
        if (!pass_names.insert(d.name).second) return declarationError(d.name, "declared twice");
        if (!d.execute) return declarationError(d.name, "has no execute function");
        for (const std::string& r : d.reads)
            if (!declared.contains(r))
                return declarationError(d.name, "reads '" + r + "', which no input or earlier pass provides");
        for (const ResourceCreation& c : d.creates) {
            if (const auto* t = std::get_if<TextureDesc>(&c.desc))
                if (const std::string problem = textureDescProblem(*t); !problem.empty())
                    return declarationError(d.name, "creates '" + c.name + "' with " + problem);
            if (created.contains(c.name) ? d.enabled && created_enabled.contains(c.name) : declared.contains(c.name))
                return declarationError(d.name, "creates '" + c.name + "' again");
            if (d.enabled) created_enabled.insert(c.name);
            if (std::find(d.writes.begin(), d.writes.end(), c.name) == d.writes.end())
                return declarationError(d.name, "creates '" + c.name + "' without listing it as written");
            created.insert(c.name);
        }
        for (const std::string& w : d.writes)
            if (!created.contains(w))
                return declarationError(d.name, "writes '" + w + "', which nothing creates before it");
        declared.insert(d.writes.begin(), d.writes.end());
    }
    for (const std::string& o : outputs_)
        if (!declared.contains(o)) return declarationError("(output)", "'" + o + "' is never written");

    // Forwards: what exists at each point of the chain.
    std::set<std::string> available;
    std::map<std::string, std::string> why_missing;
    for (const Input& in : inputs_) {
        if (in.available) available.insert(in.name);
        else why_missing[in.name] = in.why_not;
    }
    auto explainAbsence = [&](const GraphPass& p) {
        for (const std::string& w : p.declaration.writes)
            if (!available.contains(w) && !why_missing.contains(w))
                why_missing[w] = p.declaration.name + " is skipped (" + p.reason + ")";
    };
    for (GraphPass& p : passes_) {
        p.runs = false;
        p.reason = p.declaration.reason;
        if (!p.declaration.enabled) {
            explainAbsence(p);  // a skipped writer explains the absence of what it writes
            continue;
        }
        const auto& reads = p.declaration.reads;
        const auto missing = std::find_if(reads.begin(), reads.end(),
                                          [&](const std::string& r) { return !available.contains(r); });
        if (missing != reads.end()) {
            const auto why = why_missing.find(*missing);
            // An absent scene input is the whole story ("no transparent material"); an absent
            // intermediate names the resource and why its writer did not run.
            const bool is_input = std::any_of(inputs_.begin(), inputs_.end(),
                                              [&](const Input& in) { return in.name == *missing; });
            p.reason = is_input && why != why_missing.end()
                           ? why->second
                           : "needs " + *missing + ", but " +
                                 (why != why_missing.end() ? why->second : "nothing writes it");
            explainAbsence(p);
            continue;
        }
        p.runs = true;
        available.insert(p.declaration.writes.begin(), p.declaration.writes.end());
    }
    // Backwards: a pass whose writes nobody downstream reads is culled, unless it has a side
    // effect (the readback: its work is the frame's result).
    std::set<std::string> needed(outputs_.begin(), outputs_.end());
    for (auto it = passes_.rbegin(); it != passes_.rend(); ++it) {
        if (!it->runs) continue;
        const auto& writes = it->declaration.writes;
        const bool consumed = std::any_of(writes.begin(), writes.end(),
                                          [&](const std::string& w) { return needed.contains(w); });
        if (!consumed && !it->declaration.side_effect) {
            it->runs = false;
            it->reason = "nothing reads what it writes (" + joined(writes) + ")";
            continue;
        }
        needed.insert(it->declaration.reads.begin(), it->declaration.reads.end());
    }
    live_.clear();
    allocated_.clear();
    for (const GraphPass& p : passes_) {
        if (!p.runs) continue;
        for (const std::string& w : p.declaration.writes)
            if (needed.contains(w) && !live(w)) live_.push_back(w);
        for (const ResourceCreation& c : p.declaration.creates)
            if (needed.contains(c.name) || !c.only_if_read) allocated_.push_back(c.name);
    }
    return {};
}

}  // namespace gbr
