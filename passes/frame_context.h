// What the passes of one frame may read, alive from building the frame graph to the end of
// its execution: the frame's plan and inputs, and the GL services (the scene's meshes and
// textures, the program cache, the attribute-less vertex array). Everything here is read-only
// but the program cache, which compiles on first use. A pass writes only what it declared:
// its resources (PassResources) and the one CPU-side output its add function is handed
// (FrameOutputs below). While only planning (gbr info, --explain) the GL members are null and
// no execute runs.
#pragma once

#include "frame/frame_plan.h"
#include "frame/view.h"
#include "gl/vertex_array.h"
#include "passes/culled_lighting_pass.h"
#include "passes/program_cache.h"
#include "passes/readback_pass.h"
#include "passes/scene_resources.h"
#include "scene/scene.h"

namespace gbr {

struct FrameContext {
    const Scene& scene;          // static data: meshes (CPU copies), materials, ambient
    const ViewSetup& view;       // this frame's camera, at this frame's size
    const ImageSettings& image;  // this frame's background, outline
    const FramePlan& plan;       // strategy, variant, lights
    const RenderOptions& options;
    // GL side, null while planning:
    const SceneResources* resources = nullptr;
    ProgramCache* programs = nullptr;
    const gl::VertexArray* fullscreen = nullptr;  // attribute-less, for fullscreen triangles
    ShadowMapCache* shadow_cache = nullptr;       // what the persistent shadow maps hold
};

// What the passes hand back to the CPU. The graph builder gives each pass the member it
// writes and nothing else.
struct FrameOutputs {
    FrameReadback& readback;           // the readback pass (the present pass: display only)
    LightCullingResult& culling;       // light-culling; the lighting pass after it reads it
    std::uint64_t& forward_fragments;  // forward-opaque's occlusion query
    ShadowPassStats& shadows;          // the shadow-map pass: what it re-rendered
};

}  // namespace gbr
