// Per-frame GPU data: the culled light list and the frame uniforms (projection, light ranges,
// ambient, viewport, cutoff), bound at the binding points of shaders/common/bindings.glsl.
#pragma once

#include "gl/buffer.h"
#include "lighting/light_list.h"
#include "passes/scene_resources.h"
#include "render/view.h"

namespace gbr {

struct FrameResources {
    gl::Buffer lights;
    gl::Buffer uniforms;

    static FrameResources upload(const LightList& lights, const ViewSetup& view,
                                 const Scene& scene, double cutoff);
    void bind(const SceneResources& scene) const;
};

}  // namespace gbr
