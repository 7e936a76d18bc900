// The frame graph (GUIDE rule 2, after Filament's FrameGraph): each pass declares what it
// reads, what it writes and the descriptors of what it creates, and carries the function that
// executes it. compile() decides which passes run (enabled, every input present, something
// downstream consumes what they write, or a side effect such as the readback) and which
// resources are live; the renderer then allocates exactly the live resources from its pool
// and calls each running pass's execute with them. Plain data: no GL header reaches here,
// the execute functions only name the GL-side PassResources type.
#pragma once

#include "util/pixel_format.h"
#include "util/error.h"

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace gbr {

// Resource names shared by the passes, the plan and the renderer.
namespace resource {
inline constexpr const char* kOpaqueSurfaces = "scene.opaque";           // input
inline constexpr const char* kTransparentSurfaces = "scene.transparent"; // input
inline constexpr const char* kLights = "lights";                         // input (light SSBO)
inline constexpr const char* kOutlineRequest = "image.outline";          // input
inline constexpr const char* kDepth = "depth";  // the G-buffer's, or forward's own
inline constexpr const char* kRadiance = "hdr.radiance";
inline constexpr const char* kTerms = "hdr.terms";  // ambient/diffuse/specular/emission/count
inline constexpr const char* kDecodedPosition = "decoded.position";  // world P, view depth
inline constexpr const char* kDecodedNormal = "decoded.normal";      // world N, material
inline constexpr const char* kDecodedAlbedo = "decoded.albedo";      // C_dif
// G-buffer attachments are named by their layout (frame/gbuffer_layout.h): "gbuffer.NAME".
}  // namespace resource

// A 2D target the size of the frame (times `scale`, for reduced-resolution targets).
struct TextureDesc {
    PixelFormat format = PixelFormat::RGBA32F;
    double scale = 1.0;
    int layers = 1;  // several same-format targets under one name (the dump's terms)
    bool operator==(const TextureDesc&) const = default;
};

// A storage buffer of `count` elements of `element_bytes`.
struct BufferDesc {
    std::size_t element_bytes = 4;
    std::size_t count = 0;
    bool operator==(const BufferDesc&) const = default;
};

using ResourceDesc = std::variant<TextureDesc, BufferDesc>;

// Bytes a resource takes at a frame of width x height.
std::size_t resourceBytes(const ResourceDesc& desc, int width, int height);
std::string describeResource(const ResourceDesc& desc);  // "RGBA32F", "5 x RGBA32F", "buffer 64 x 16 B"

struct ResourceCreation {
    std::string name;
    ResourceDesc desc;
    // Allocated only when a later pass or an output reads it (the dump's terms, the ids);
    // otherwise a running creator always gets it, read or not (forward's depth buffer,
    // which its own depth test needs).
    bool only_if_read = false;
};

class PassResources;  // GL side (passes/target_pool.h): the allocated resources
using PassExecute = std::function<Result<void>(PassResources&)>;

struct PassDeclaration {
    std::string name;
    std::vector<std::string> reads;
    std::vector<std::string> writes;            // every resource it writes, created or not
    std::vector<ResourceCreation> creates;      // what it allocates (a subset of writes)
    bool enabled = true;
    std::string reason;                         // why it is enabled, or why not
    bool side_effect = false;                   // runs although no pass reads its writes
    PassExecute execute;
};

struct GraphPass {
    PassDeclaration declaration;
    std::string reason;  // why it runs, or why it is skipped (after compile())
    bool runs = false;
};

class PassGraph {
public:
    // An input the scene provides, or does not (with the reason, e.g. "no transparent material").
    void addInput(std::string resource, bool available, std::string why_not = {});
    // Adds a pass, in execution order.
    void addPass(PassDeclaration declaration);
    // A resource the frame hands out without a pass reading it (kept alive as if read).
    void addOutput(std::string resource);

    // Decides which passes run: forwards, a pass runs only when enabled and every resource it
    // reads is an available input or written by an earlier running pass; backwards from the
    // outputs and the side-effect passes, a pass is culled when nothing downstream reads
    // what it writes. Errors (programmer errors in the frame's declaration, caught by tests):
    // two passes of one name, a pass without an execute function, a read of a resource that
    // no input and no earlier pass declares, a write nothing creates, a resource created by
    // two enabled passes (alternative creators, at most one enabled, are fine), a created
    // resource not listed in writes.
    Result<void> compile();

    const std::vector<GraphPass>& passes() const { return passes_; }
    // Whether the named pass runs; an unknown name throws std::logic_error (never a silent no).
    bool runs(std::string_view pass) const;
    // Written by a running pass and read by a later running pass or an output.
    bool live(std::string_view resource) const;
    const std::vector<std::string>& liveResources() const { return live_; }
    // What the frame allocates: every resource a running pass creates, except those created
    // only_if_read that nothing reads. In creation order.
    const std::vector<std::string>& allocatedResources() const { return allocated_; }
    // The descriptor of a created resource (nullptr for inputs and unknown names).
    const ResourceDesc* descriptor(std::string_view resource) const;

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
    std::vector<std::string> allocated_;
};

}  // namespace gbr
