// The renderer: lives as long as its GL context and across frames. A scene is uploaded once
// (meshes, textures, the material table); each frame then changes only the camera, the
// light list and the frame uniforms, builds the frame graph, allocates its live targets from
// a pool kept across frames of the same size, and runs the passes in order. `gbr render`,
// `gbr dump`, the benchmark and the viewer all go through renderFrame().
#pragma once

#include "frame/frame_plan.h"
#include "frame/shading_origin.h"
#include "gl/vertex_array.h"
#include "passes/culled_lighting_pass.h"
#include "passes/frame_resources.h"
#include "passes/program_cache.h"
#include "passes/readback_pass.h"
#include "passes/scene_resources.h"
#include "passes/target_pool.h"
#include "scene/scene.h"
#include "util/error.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace gbr {

struct PassTiming {
    std::string pass;
    double ms = 0.0;
};

struct FrameResult : FrameReadback {
    // Strategy forward: fragments that ran the lighting shader (an occlusion query over the
    // forward-opaque pass), overdraw included.
    std::uint64_t forward_fragments = 0;
    FramePlan plan;
    std::vector<PassTiming> timings;  // wall ms around glFinish, per pass run
    double total_ms = 0.0;            // the frame: planning, per-frame uploads, every pass
    double upload_ms = 0.0;           // the scene upload that preceded it (render() only)
    std::size_t covered_pixels = 0;
    std::uint64_t pixel_light_pairs = 0;  // lights evaluated, counted by the shaders (forward: overdraw)
    std::uint64_t oracle_pairs = 0;       // with RenderOptions::oracle: pairs reaching the cutoff
    bool oracle_counted = false;
    LightCullingStats culling;            // tiled and clustered
    std::size_t target_bytes = 0;         // what the frame's pooled targets take
    ShadowPassStats shadows;              // shadow maps re-rendered this frame (cached otherwise)
};

// What changes from frame to frame.
struct FrameInput {
    Camera camera;
    ImageSettings image;          // size, background, outline
    std::span<const Light> lights;
};
FrameInput frameInputOf(const Scene& scene);

struct GlInfo {
    std::string backend;
    std::string version;
    std::string renderer;
    std::string vendor;
};
GlInfo queryGlInfo(const std::string& backend);

class Renderer {
public:
    Renderer();

    // Plans a frame of `scene` without GL (--explain, gbr info): the same graph a frame builds.
    static Result<FramePlan> plan(const Scene& scene, const RenderOptions& options);

    // Uploads the scene; it must stay alive and unchanged while frames render from it.
    Result<void> setScene(const Scene& scene);
    // One frame of the uploaded scene.
    Result<FrameResult> renderFrame(const FrameInput& input, const RenderOptions& options);
    // setScene(scene), then one frame with the scene's own camera, image and lights.
    Result<FrameResult> render(const Scene& scene, const RenderOptions& options);

    // Called before each pass that runs, with its name, its place among the passes that run
    // and their count: what a progress line shows during a long frame. Empty: not called.
    using PassObserver =
        std::function<void(const std::string& pass, std::size_t index, std::size_t count)>;
    void setPassObserver(PassObserver observer) { pass_observer_ = std::move(observer); }

    const ProgramCache& programs() const { return programs_; }
    const TargetPool& targets() const { return pool_; }
    double lastUploadMs() const { return upload_ms_; }

private:
    ProgramCache programs_;
    gl::VertexArray fullscreen_;
    TargetPool pool_;
    FrameResources frame_buffers_;
    LightListTables light_lists_;    // imported into each frame as light.cells, light.indices
    LightCullingResult culling_;     // what the last frame's light-culling published
    ShadowMapCache shadow_cache_;    // the views the persistent shadow maps hold
    const Scene* scene_ = nullptr;
    std::optional<SceneResources> resources_;
    std::vector<Box> mesh_bounds_;  // of scene_, for each frame's shading origin
    double upload_ms_ = 0.0;
    PassObserver pass_observer_;
};

}  // namespace gbr
