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
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace gbr {

// Resource names shared by the passes, the plan and the renderer.
namespace resource {
inline constexpr const char* kOpaqueSurfaces = "scene.opaque";           // input
inline constexpr const char* kTransparentSurfaces = "scene.transparent"; // input
// Imported tables (TargetPool::importTable): GL buffers that live across frames, read by the
// passes that declare them and bound for those passes alone (passes/frame_tables.h).
inline constexpr const char* kLights = "lights";                 // the light list's GPU records
inline constexpr const char* kLightReach = "lights.reach";       // their reach spheres
inline constexpr const char* kMaterials = "scene.materials";     // the material table
inline constexpr const char* kShadowRecords = "shadow.records";  // per map, its lookup record
inline constexpr const char* kShadowMaps = "shadow.maps";        // every map's layers (R32F)
inline constexpr const char* kShadowDepth = "shadow.depth";      // the shadow pass's depth test
inline constexpr const char* kOutlineRequest = "image.outline";          // input
inline constexpr const char* kDepth = "depth";  // the G-buffer's, or forward's own
inline constexpr const char* kRadiance = "hdr.radiance";
inline constexpr const char* kTerms = "hdr.terms";  // ambient/diffuse/specular/emission/count
// The radiance after the transparent surfaces are blended over it, and after the outline
// is drawn into it: the versions (ResourceModification) that the frame's readers read.
inline constexpr const char* kBlendedRadiance = "hdr.radiance@transparency";
inline constexpr const char* kFinalRadiance = "hdr.radiance@outline";
// RGBA8 display values (tonemapped and sRGB-encoded, or a debug view's mapping): what a
// window shows and the benchmark's frame ends with (SPEC 9).
inline constexpr const char* kDisplayColor = "display.color";
inline constexpr const char* kDecodedPosition = "decoded.position";  // world P, view depth
inline constexpr const char* kDecodedNormal = "decoded.normal";      // world N, material
inline constexpr const char* kDecodedAlbedo = "decoded.albedo";      // C_dif
// G-buffer attachments are named by their layout (frame/gbuffer_layout.h): "gbuffer.NAME".
}  // namespace resource

// What a texture is: one 2D image, a 2D array, a cube map or an array of cube maps.
enum class TextureKind : std::uint8_t { Texture2D, Texture2DArray, CubeMap, CubeMapArray };
const char* textureKindName(TextureKind kind);  // "2D", "2D array", "cube", "cube array"

// How long a resource's contents live. Transient: the frame's; released when a frame no
// longer declares it, and resized with the frame when its size is frame-relative. Persistent:
// kept across frames and resizes (a shadow map, a light's cached data) until a frame declares
// it with another descriptor or its owner marks it stale (TargetPool::markStale).
enum class Lifetime : std::uint8_t { Transient, Persistent };

// A texture the graph allocates. Its size is the frame's times `scale` (frame-relative), or
// `width` x `height` texels when both are set (absolute: a shadow map's resolution).
struct TextureDesc {
    PixelFormat format = PixelFormat::RGBA32F;
    double scale = 1.0;  // frame-relative size: the frame's, times this
    int width = 0;       // absolute size, when width and height are > 0
    int height = 0;
    TextureKind kind = TextureKind::Texture2D;
    int layers = 1;  // array layers (2D arrays: the dump's terms) or cubes (cube arrays)
    int levels = 1;  // mip levels
    Lifetime lifetime = Lifetime::Transient;
    bool operator==(const TextureDesc&) const = default;

    bool frameRelative() const { return width <= 0 || height <= 0; }
    bool isCube() const { return kind == TextureKind::CubeMap || kind == TextureKind::CubeMapArray; }
    // 2D images it holds at each level: layers, times six faces per cube.
    int images() const { return (isCube() ? 6 : 1) * layers; }
};

struct TextureExtent {
    int width = 0;
    int height = 0;
};
// The texels of level 0 at a frame of frame_width x frame_height.
TextureExtent textureExtent(const TextureDesc& desc, int frame_width, int frame_height);
// What makes a descriptor impossible (a cube that is not square, layers on a 2D texture, more
// levels than the size halves to 1x1, a size below 1); empty when it is fine.
std::string textureDescProblem(const TextureDesc& desc);

// A storage buffer of `count` elements of `element_bytes`.
struct BufferDesc {
    std::size_t element_bytes = 4;
    std::size_t count = 0;
    Lifetime lifetime = Lifetime::Transient;
    bool operator==(const BufferDesc&) const = default;
};

using ResourceDesc = std::variant<TextureDesc, BufferDesc>;

// Bytes a resource takes at a frame of width x height: every level, layer and face.
std::size_t resourceBytes(const ResourceDesc& desc, int width, int height);
// "RGBA32F", "2D array of 5 x RGBA32F", "cube 1024x1024 Depth32F, 11 levels, persistent",
// "RGBA32F at 0.5x", "buffer 64 x 16 B".
std::string describeResource(const ResourceDesc& desc);
bool isFrameRelative(const ResourceDesc& desc);  // textures sized by the frame; buffers are not
bool isPersistent(const ResourceDesc& desc);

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

// A read-modify-write, made explicit: the pass reads version `input` of a resource and writes
// the next version, `output`, into the same texels (blending the transparent surfaces over
// the lit image, drawing the outline into it). `output` is a new name that later passes read;
// the graph orders the pass after `input`'s writer and after every other reader of `input`
// (their reads must see the texels before it changes them). When the pass does not run, its
// output is its input, unchanged (forwarded), so readers downstream never depend on which
// optional passes ran. Names: versionName(resource, pass).
struct ResourceModification {
    std::string input;
    std::string output;
};
// "hdr.radiance" modified by "transparency": "hdr.radiance@transparency".
std::string versionName(std::string_view resource, std::string_view pass);

struct PassDeclaration {
    std::string name;
    std::vector<std::string> reads;
    std::vector<std::string> writes;            // every resource it writes, created or not
    std::vector<ResourceCreation> creates;      // what it allocates (a subset of writes)
    std::vector<ResourceModification> modifies;  // read one version, write the next (added to reads, writes)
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
    // Adds a pass. Passes run in the order their declarations imply (a reader after the
    // writer of what it reads, a modifier after the other readers of the version it
    // modifies); among passes the declarations leave unordered, in the order added.
    // The inputs and outputs of `modifies` are added to reads and writes.
    void addPass(PassDeclaration declaration);
    // A resource the frame hands out without a pass reading it (kept alive as if read).
    void addOutput(std::string resource);

    // Orders the passes by their declarations, then decides which run: forwards, a pass runs
    // only when enabled and every resource it reads is an available input or written by a
    // running pass before it (a modification that does not run forwards its input);
    // backwards from the outputs and the side-effect passes, a pass is culled when nothing
    // downstream reads what it writes. Errors (programmer errors in the frame's declaration,
    // caught by tests): two passes of one name, a pass without an execute function, a read
    // of a resource that no input and no pass declares, a write the pass neither creates nor
    // declares as a modification, one version modified by two passes, a cycle, a resource
    // created by two enabled passes (alternative creators, at most one enabled, are fine), a
    // created resource not listed in writes, an impossible texture descriptor.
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
    // The resource whose texels a name holds: itself for inputs and created resources, the
    // modified resource for a version ("hdr.radiance@outline" -> "hdr.radiance").
    std::string physicalName(std::string_view name) const;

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
    std::map<std::string, std::string, std::less<>> physical_;  // version -> resource
};

}  // namespace gbr
