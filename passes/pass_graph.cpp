#include "passes/pass_graph.h"

#include <algorithm>
#include <map>
#include <set>

namespace gbr {

namespace {
std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}
}  // namespace

void PassGraph::addInput(std::string resource, bool available, std::string why_not) {
    inputs_.push_back({std::move(resource), available, std::move(why_not)});
}

void PassGraph::addPass(PassDeclaration declaration, bool enabled, std::string reason) {
    passes_.push_back({std::move(declaration), enabled, std::move(reason), false});
}

void PassGraph::addOutput(std::string resource) { outputs_.push_back(std::move(resource)); }

bool PassGraph::runs(std::string_view pass) const {
    for (const GraphPass& p : passes_)
        if (p.declaration.name == pass) return p.runs;
    return false;
}

bool PassGraph::live(std::string_view resource) const {
    return std::find(live_.begin(), live_.end(), resource) != live_.end();
}

void PassGraph::compile() {
    // Forwards: what exists at each point of the chain.
    std::set<std::string> available;
    std::map<std::string, std::string> why_missing;
    for (const Input& in : inputs_) {
        if (in.available) available.insert(in.name);
        else why_missing[in.name] = in.why_not;
    }
    for (GraphPass& p : passes_) {
        p.runs = false;
        if (!p.enabled) {
            // A skipped writer explains the absence of what it would have written.
            for (const std::string& w : p.declaration.writes)
                if (!available.contains(w) && !why_missing.contains(w))
                    why_missing[w] = p.declaration.name + " is skipped (" + p.reason + ")";
            continue;
        }
        const auto missing = std::find_if(p.declaration.reads.begin(), p.declaration.reads.end(),
                                          [&](const std::string& r) { return !available.contains(r); });
        if (missing != p.declaration.reads.end()) {
            const auto why = why_missing.find(*missing);
            // An absent scene input is the whole story ("no transparent material"); an absent
            // intermediate names the resource and why its writer did not run.
            const bool is_input = std::any_of(inputs_.begin(), inputs_.end(),
                                              [&](const Input& in) { return in.name == *missing; });
            p.reason = is_input && why != why_missing.end()
                           ? why->second
                           : "needs " + *missing + ", but " +
                                 (why != why_missing.end() ? why->second : "nothing writes it");
            for (const std::string& w : p.declaration.writes)
                if (!available.contains(w) && !why_missing.contains(w))
                    why_missing[w] = p.declaration.name + " is skipped (" + p.reason + ")";
            continue;
        }
        p.runs = true;
        for (const std::string& w : p.declaration.writes) available.insert(w);
    }
    // Backwards: a pass whose writes nobody downstream reads is culled.
    std::set<std::string> needed(outputs_.begin(), outputs_.end());
    for (auto it = passes_.rbegin(); it != passes_.rend(); ++it) {
        if (!it->runs) continue;
        const auto& writes = it->declaration.writes;
        const bool consumed = std::any_of(writes.begin(), writes.end(),
                                          [&](const std::string& w) { return needed.contains(w); });
        if (!consumed) {
            it->runs = false;
            it->reason = "nothing reads what it writes (" + joined(writes) + ")";
            continue;
        }
        needed.insert(it->declaration.reads.begin(), it->declaration.reads.end());
    }
    live_.clear();
    for (const GraphPass& p : passes_) {
        if (!p.runs) continue;
        for (const std::string& w : p.declaration.writes)
            if (needed.contains(w) && !live(w)) live_.push_back(w);
    }
}

}  // namespace gbr
