// The frame's pass graph (GUIDE rule 2, after Filament's FrameGraph): every pass declares the
// resources it reads and writes; the graph keeps a pass only when the scene enables it, every
// resource it reads exists, and something downstream (a kept pass or a frame output) reads
// what it writes. The resources to allocate are exactly the live ones: written by a kept pass
// and read by a later kept pass or an output. Plain data, no GL; docs/pipeline.md draws it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gbr {

// Resource names shared by the pass declarations, the plan and the renderer.
namespace resource {
inline constexpr const char* kOpaqueSurfaces = "scene.opaque";           // input
inline constexpr const char* kTransparentSurfaces = "scene.transparent"; // input
inline constexpr const char* kLights = "lights";                         // input
inline constexpr const char* kOutlineRequest = "image.outline";          // input
inline constexpr const char* kPosition = "gbuffer.position";
inline constexpr const char* kNormal = "gbuffer.normal";
inline constexpr const char* kAlbedo = "gbuffer.albedo";
inline constexpr const char* kEmission = "gbuffer.emission";  // only with emissive textures
inline constexpr const char* kIds = "gbuffer.ids";
inline constexpr const char* kDepth = "depth";  // the G-buffer's, or forward's own
inline constexpr const char* kRadiance = "hdr.radiance";
inline constexpr const char* kTerms = "hdr.terms";  // ambient/diffuse/specular/emission/count
inline constexpr const char* kPng = "image.png";    // tonemapped 8-bit sRGB
}  // namespace resource

struct PassDeclaration {
    std::string name;
    std::vector<std::string> reads;
    std::vector<std::string> writes;
};

struct GraphPass {
    PassDeclaration declaration;
    bool enabled = false;  // the strategy and options ask for it
    std::string reason;    // why it runs, or why it is skipped (filled in by compile())
    bool runs = false;     // after compile()
};

class PassGraph {
public:
    // An input the scene provides, or does not (with the reason, e.g. "no transparent material").
    void addInput(std::string resource, bool available, std::string why_not = {});
    // Adds a pass, in execution order. `reason` says why it is enabled or why not.
    void addPass(PassDeclaration declaration, bool enabled, std::string reason);
    // A resource the frame hands out (read back, written to a file).
    void addOutput(std::string resource);
    // Decides which passes run: forwards, a pass runs only when enabled and every resource
    // it reads is an available input or written by an earlier running pass; backwards from
    // the outputs, a pass is culled when nothing downstream reads what it writes.
    void compile();

    const std::vector<GraphPass>& passes() const { return passes_; }
    bool runs(std::string_view pass) const;
    // Written by a running pass and read by a later running pass or an output.
    bool live(std::string_view resource) const;
    const std::vector<std::string>& liveResources() const { return live_; }

private:
    struct Input {
        std::string name;
        bool available;
        std::string why_not;
    };
    std::vector<Input> inputs_;
    std::vector<GraphPass> passes_;
    std::vector<std::string> outputs_;
    std::vector<std::string> live_;
};

}  // namespace gbr
