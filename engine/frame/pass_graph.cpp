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
    auto addOnce = [](std::vector<std::string>& names, const std::string& name) {
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    };
    for (const ResourceModification& m : declaration.modifies) {
        addOnce(declaration.reads, m.input);
        addOnce(declaration.writes, m.output);
    }
    passes_.push_back({std::move(declaration), {}, false});
}

void PassGraph::addOutput(std::string resource) { outputs_.push_back(std::move(resource)); }

bool PassGraph::runs(std::string_view pass) const {
    for (const GraphPass& p : passes_)
        if (p.declaration.name == pass) return p.runs;
    throw std::logic_error("frame graph: unknown pass '" + std::string(pass) + "'");
}

bool PassGraph::live(std::string_view resource) const {
    return std::any_of(live_.begin(), live_.end(),
                       [&](const std::string& l) { return l == resource || physicalName(l) == resource; });
}

const ResourceDesc* PassGraph::descriptor(std::string_view name) const {
    const std::string resource = physicalName(name);
    const ResourceDesc* declared = nullptr;  // of a creator that does not run
    for (const GraphPass& p : passes_)
        for (const ResourceCreation& c : p.declaration.creates)
            if (c.name == resource) {
                if (p.runs) return &c.desc;
                if (!declared) declared = &c.desc;
            }
    return declared;
}

std::string versionName(std::string_view resource, std::string_view pass) {
    return std::string(resource) + "@" + std::string(pass);
}

std::string PassGraph::physicalName(std::string_view name) const {
    const auto it = physical_.find(name);
    return it != physical_.end() ? it->second : std::string(name);
}

namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

const ResourceModification* modificationWriting(const PassDeclaration& d, const std::string& output) {
    for (const ResourceModification& m : d.modifies)
        if (m.output == output) return &m;
    return nullptr;
}

}  // namespace

Result<void> PassGraph::compile() {
    // The declaration itself: every name resolves, nothing is created twice, every write is
    // the pass's own creation or a declared modification. A resource may have alternative
    // creators (the G-buffer's depth or forward's own), of which at most one may be enabled.
    std::set<std::string> pass_names, inputs, produced, modified_versions;
    std::map<std::string, std::vector<std::size_t>> producers;  // name -> passes that create or output it
    std::set<std::string> created_enabled;
    for (const Input& in : inputs_) inputs.insert(in.name);
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        const PassDeclaration& d = passes_[i].declaration;
        if (!pass_names.insert(d.name).second) return declarationError(d.name, "declared twice");
        if (!d.execute) return declarationError(d.name, "has no execute function");
        for (const ResourceCreation& c : d.creates) {
            if (const auto* t = std::get_if<TextureDesc>(&c.desc))
                if (const std::string problem = textureDescProblem(*t); !problem.empty())
                    return declarationError(d.name, "creates '" + c.name + "' with " + problem);
            if (inputs.contains(c.name) || (d.enabled && created_enabled.contains(c.name)))
                return declarationError(d.name, "creates '" + c.name + "' again");
            if (d.enabled) created_enabled.insert(c.name);
            if (!contains(d.writes, c.name))
                return declarationError(d.name, "creates '" + c.name + "' without listing it as written");
            producers[c.name].push_back(i);
        }
        for (const ResourceModification& m : d.modifies) {
            if (!modified_versions.insert(m.input).second)
                return declarationError(d.name, "modifies '" + m.input +
                                                    "', which another pass modifies too (modify its output instead)");
            if (inputs.contains(m.output) || producers.contains(m.output))
                return declarationError(d.name, "writes version '" + m.output + "', a name already in use");
            producers[m.output].push_back(i);
        }
        for (const std::string& w : d.writes) {
            const bool own = std::any_of(d.creates.begin(), d.creates.end(),
                                         [&](const ResourceCreation& c) { return c.name == w; });
            if (!own && !modificationWriting(d, w))
                return declarationError(d.name, "writes '" + w +
                                                    "', which it neither creates nor declares as a modification");
        }
    }
    for (const GraphPass& p : passes_)
        for (const std::string& r : p.declaration.reads)
            if (!inputs.contains(r) && !producers.contains(r))
                return declarationError(p.declaration.name, "reads '" + r + "', which no input or pass provides");
    for (const std::string& o : outputs_)
        if (!inputs.contains(o) && !producers.contains(o))
            return declarationError("(output)", "'" + o + "' is never written");
    // The order: a pass after the producers of what it reads; a modifier of version v after
    // every other reader of v. Kahn's algorithm, taking the earliest-added ready pass first,
    // so passes the declarations leave unordered keep the order they were added in.
    const std::size_t n = passes_.size();
    std::vector<std::set<std::size_t>> after(n);  // after[i]: passes that must run before i
    for (std::size_t i = 0; i < n; ++i) {
        const PassDeclaration& d = passes_[i].declaration;
        for (const std::string& r : d.reads)
            if (const auto it = producers.find(r); it != producers.end())
                for (std::size_t q : it->second)
                    if (q != i) after[i].insert(q);
        for (const ResourceModification& m : d.modifies)
            for (std::size_t j = 0; j < n; ++j)
                if (j != i && contains(passes_[j].declaration.reads, m.input)) after[i].insert(j);
    }
    std::vector<std::size_t> order;
    std::vector<bool> placed(n, false);
    while (order.size() < n) {
        std::size_t next = n;
        for (std::size_t i = 0; i < n && next == n; ++i)
            if (!placed[i] && std::all_of(after[i].begin(), after[i].end(), [&](std::size_t q) { return placed[q]; }))
                next = i;
        if (next == n) {
            std::vector<std::string> stuck;
            for (std::size_t i = 0; i < n; ++i)
                if (!placed[i]) stuck.push_back(passes_[i].declaration.name);
            return declarationError(stuck.front(), "is in a cycle of declarations among " + joined(stuck));
        }
        placed[next] = true;
        order.push_back(next);
    }
    std::vector<GraphPass> sorted;
    sorted.reserve(n);
    for (std::size_t i : order) sorted.push_back(std::move(passes_[i]));
    passes_ = std::move(sorted);
    // Each version names its resource's texels: in this order a version's writer comes before
    // its modifier, so one walk resolves versions of versions.
    physical_.clear();
    for (const GraphPass& p : passes_)
        for (const ResourceModification& m : p.declaration.modifies) physical_[m.output] = physicalName(m.input);

    // Forwards: what exists at each point of the chain. A modification that does not run
    // leaves its input unchanged: its output exists when its input does.
    std::set<std::string> available;
    std::map<std::string, std::string> why_missing;
    for (const Input& in : inputs_) {
        if (in.available) available.insert(in.name);
        else why_missing[in.name] = in.why_not;
    }
    auto skip = [&](GraphPass& p) {
        for (const ResourceModification& m : p.declaration.modifies)
            if (available.contains(m.input)) available.insert(m.output);  // forwarded
        // A skipped writer explains the absence of what it writes.
        for (const std::string& w : p.declaration.writes)
            if (!available.contains(w) && !why_missing.contains(w))
                why_missing[w] = p.declaration.name + " is skipped (" + p.reason + ")";
    };
    for (GraphPass& p : passes_) {
        p.runs = false;
        p.reason = p.declaration.reason;
        if (!p.declaration.enabled) {
            skip(p);
            continue;
        }
        const auto& reads = p.declaration.reads;
        const auto missing = std::find_if(reads.begin(), reads.end(),
                                          [&](const std::string& r) { return !available.contains(r); });
        if (missing != reads.end()) {
            const auto why = why_missing.find(*missing);
            // An absent scene input is the whole story ("no transparent material"); an absent
            // intermediate names the resource and why its writer did not run.
            const bool is_input = inputs.contains(*missing);
            p.reason = is_input && why != why_missing.end()
                           ? why->second
                           : "needs " + *missing + ", but " +
                                 (why != why_missing.end() ? why->second : "nothing writes it");
            skip(p);
            continue;
        }
        p.runs = true;
        available.insert(p.declaration.writes.begin(), p.declaration.writes.end());
    }
    // Backwards: a pass whose writes nobody downstream reads is culled, unless it has a side
    // effect (the readback: its work is the frame's result). A needed version that a skipped
    // modification forwards needs that modification's input.
    std::set<std::string> needed(outputs_.begin(), outputs_.end());
    for (auto it = passes_.rbegin(); it != passes_.rend(); ++it) {
        const auto& writes = it->declaration.writes;
        if (it->runs) {
            const bool consumed = std::any_of(writes.begin(), writes.end(),
                                              [&](const std::string& w) { return needed.contains(w); });
            if (!consumed && !it->declaration.side_effect) {
                it->runs = false;
                it->reason = "nothing reads what it writes (" + joined(writes) + ")";
            } else {
                needed.insert(it->declaration.reads.begin(), it->declaration.reads.end());
                continue;
            }
        }
        for (const ResourceModification& m : it->declaration.modifies)
            if (needed.contains(m.output)) needed.insert(m.input);
    }
    live_.clear();
    allocated_.clear();
    for (const GraphPass& p : passes_) {
        if (!p.runs) continue;
        for (const std::string& w : p.declaration.writes)
            if (needed.contains(w) && !live(w)) live_.push_back(w);
        for (const ResourceCreation& c : p.declaration.creates)
            if (needed.contains(c.name) || !c.only_if_read)
                allocated_.push_back(c.name);
    }
    return {};
}

}  // namespace gbr
