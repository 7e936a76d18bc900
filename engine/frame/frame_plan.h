// The plan of SPEC 5 for one frame, decided before any GL call: the lighting strategy, the
// culled light list, the shader variant with the reason for each path, and (recorded from
// the compiled frame graph) which passes run and why the others are skipped, the G-buffer
// attachments and the other targets. `--explain`, `gbr info SCENE` and `--stats` print it.
// Plain data: no GL.
#pragma once

#include "frame/display_view.h"
#include "frame/gbuffer_layout.h"
#include "frame/pass_graph.h"
#include "frame/shader_variant.h"
#include "frame/shadow_plan.h"
#include "lighting/cutoff_bound.h"
#include "lighting/light_list.h"
#include "scene/scene.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gbr {

enum class LightingStrategy { Auto, Forward, DeferredNaive, Volumes, Tiled, Clustered };

// Every strategy that renders (not Auto), in SPEC 5's order.
inline constexpr LightingStrategy kStrategies[] = {LightingStrategy::Forward, LightingStrategy::DeferredNaive,
                                                   LightingStrategy::Volumes, LightingStrategy::Tiled,
                                                   LightingStrategy::Clustered};

const char* strategyName(LightingStrategy s);
std::optional<LightingStrategy> strategyFromName(std::string_view name);  // "auto" too
// Whether the strategy shades from a G-buffer (and so has a geometry pass).
bool strategyUsesGBuffer(LightingStrategy s);

// Where strategy tiled culls its lights (--culling; SPEC 5 allows tile depth bounds "compute or
// CPU" and names no option): Cpu reads the depth back and bins on the CPU
// (lighting/light_binning.h), Gpu culls and shades in one compute shader per tile
// (shaders/tiled_lighting.comp), Auto picks from the measurements of docs/benchmarks.md.
enum class LightCulling { Auto, Cpu, Gpu };
const char* cullingName(LightCulling c);
std::optional<LightCulling> cullingFromName(std::string_view name);

struct RenderOptions {
    LightingStrategy strategy = LightingStrategy::Auto;
    GBufferLayoutKind gbuffer = GBufferLayoutKind::Full;
    double cutoff = 1e-3;    // SPEC 4.4
    int tile_size = 16;      // tiled and clustered: pixels per tile side
    int cluster_slices = 24; // clustered: exponential depth slices
    LightCulling culling = LightCulling::Auto;  // tiled: where the lights are culled
    bool oracle = false;     // count the pairs that reach the cutoff (benchmark; CPU work)
    bool write_ids = false;  // object/primitive ids (dumps, coverage comparison)
    bool dump = false;       // keep every G-buffer layer and lighting term (gbr dump)
    // For tests and measurements only: turns off every skip that cannot change the image
    // (the transparency pass with nothing to draw, every light type, specular, toon and
    // texture code compiled in, the ids attachment allocated, zero-intensity and out-of-view
    // lights kept), so a test can check that skipping changes no pixel and a benchmark can
    // measure what the skips save. Passes that would change the image (outline) stay as asked.
    bool disable_skips = false;
    // Set: the frame ends on the GPU (gbr view) with the tonemap or a debug view into an
    // 8-bit target, presented to the window, instead of the readback to the CPU.
    std::optional<DisplayOutput> display;
    // --shadow-budget: the bytes the shadow maps and their depth buffer may take (SPEC 4.5).
    std::size_t shadow_budget_bytes = std::size_t(512) << 20;
};

struct PlannedPass {
    std::string name;
    bool runs = false;
    std::string reason;  // why it runs or why it is skipped
    std::vector<std::string> reads;   // resource names of frame/pass_graph.h
    std::vector<std::string> writes;
};

// One shader path of the variant (a ShaderFeatures flag): compiled in or out, and why.
struct ShaderPathDecision {
    std::string name;  // as in ShaderFeatures::describe()
    bool compiled = false;
    std::string reason;
};

// One allocated target, for --explain and --stats.
struct TargetInfo {
    std::string name;
    std::string format;
    int bytes_per_pixel = 0;     // of a target sized by the frame; 0 for fixed-size ones
    std::size_t bytes = 0;       // at this frame's size: every level, layer and face
    bool frame_relative = true;  // sized by the frame (else fixed: a shadow map)
};

struct FramePlan {
    LightingStrategy strategy = LightingStrategy::DeferredNaive;  // resolved, never Auto
    GBufferLayoutKind layout = GBufferLayoutKind::Full;
    std::vector<PlannedPass> passes;
    ShaderFeatures features;
    std::vector<ShaderPathDecision> shader_paths;  // one per ShaderFeatures flag
    std::vector<TargetInfo> attachments;  // G-buffer, only the live ones; empty for forward
    int gbuffer_bytes_per_pixel = 0;
    std::vector<TargetInfo> targets;  // the other render targets the frame allocates
    std::vector<std::string> live_resources;  // of the pass graph, in the order they appear
    LightList lights;  // the culled list, in view space
    CutoffBound cutoff;  // what --cutoff can cost the image (lighting/cutoff_bound.h)
    std::size_t triangles = 0;
    std::size_t transparent_draws = 0;
    std::vector<std::string> warnings;
    // Scene::lights indices of the shadow-casting lights (SPEC 4.5); --explain names them.
    std::vector<std::size_t> shadow_casters;
    // The GL shadow maps of the kept shadow-casting lights (frame/shadow_plan.h), set by
    // planFrameShadows.
    ShadowPlan shadow_maps;
    std::string strategy_reason;  // why auto chose it, or "asked for"

    // Whether the named pass runs; an unknown name throws std::logic_error.
    bool runs(const std::string& pass) const;
    std::string explain() const;  // the human-readable plan
};

// The decisions that precede the graph: strategy, lights, variant, counts.
FramePlan decideFrame(const Scene& scene, const RenderOptions& options, LightList lights);

// Plans the shadow maps of the frame's kept lights (frame/shadow_plan.h) and compiles the
// shadow lookup into the variant when there is one. `lights` are the frame's input lights.
void planFrameShadows(FramePlan& plan, std::span<const Light> lights, const ViewSetup& view, const SceneBox& box,
                      std::size_t budget_bytes);

// Copies what the compiled graph decided into the plan (passes, live resources, targets with
// their bytes at a frame of width x height) and narrows the variant to what is live (ids and
// terms are written only where something reads).
void recordGraph(FramePlan& plan, const PassGraph& graph, int width, int height);

}  // namespace gbr
