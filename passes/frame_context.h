// What the passes of one frame may need, alive from building the frame graph to the end of
// its execution. Each pass's add function captures it; while only planning (gbr info,
// --explain) the GL members are null and no execute runs.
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
    FrameReadback* readback = nullptr;            // where the readback pass puts the images
    LightCullingBuffers* culling = nullptr;       // tiled and clustered: the lists, across frames
};

}  // namespace gbr
