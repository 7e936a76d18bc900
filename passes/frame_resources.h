// Per-frame GPU data: the culled light list and its reach spheres (buffer textures, imported
// into the frame graph as "lights" and "lights.reach" and bound for the passes that declare
// them, passes/frame_tables.h), and the frame-wide constants every shader may read: the frame
// uniforms (projection, light ranges, ambient, viewport, cutoff), the shadow maps' records
// (a uniform block, frame-wide: the maps themselves are bound per pass) and the pair counters, bound
// once per frame at the binding points of shaders/common/bindings.glsl. The buffers live
// across frames and are rewritten in place; the light buffer grows (never shrinks) when a
// frame has more lights than it holds.
#pragma once

#include "frame/shadow_plan.h"
#include "frame/view.h"
#include "gl/buffer.h"
#include "gl/buffer_texture.h"
#include "lighting/light_list.h"
#include "passes/scene_resources.h"
#include "passes/target_pool.h"

namespace gbr {

class FrameResources {
public:
    // `environment`: Scene::environment, the I_env metals reflect (0 outside the default rig).
    void update(const LightList& lights, const ViewSetup& view, const glm::dvec3& ambient,
                double environment, const glm::dvec3& background, double cutoff,
                const ShadowPlan& shadows);
    // Binds the uniforms and the counters (frame-wide) and imports the tables into `pool`.
    void bind(const SceneResources& scene, TargetPool& pool) const;
    // The pixel-light pairs the lighting shaders counted this frame (zeroed by update()).
    std::uint64_t evaluatedPairs() const;

private:
    gl::BufferTexture lights_;  // LightList::lights as RGBA32F texels, 4 per light
    gl::BufferTexture reach_;   // LightList::reach_spheres, 1 texel per light
    // ShadowPlan::records (frame/shadow_plan.h) in the ShadowRecords uniform block; created by
    // the first frame with a shadow map.
    // The block: the casting lights' ends (uvec4), then kMaxShadowMaps records.
    static constexpr std::size_t kShadowRecordsCapacity = std::size_t(kMaxShadowMaps) * kShadowRecordVec4s;
    static constexpr std::size_t kShadowBlockBytes = 16 + kShadowRecordsCapacity * sizeof(glm::vec4);
    static_assert(kShadowBlockBytes <= 16384, "GL 4.5 guarantees uniform blocks of 16384 bytes");
    gl::Buffer shadow_records_;
    gl::Buffer uniforms_;
    gl::Buffer counters_;
};

}  // namespace gbr
