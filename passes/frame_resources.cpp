#include "passes/frame_resources.h"

#include "passes/bindings.h"

#include <algorithm>
#include <span>

namespace gbr {

void FrameResources::update(const LightList& lights, const ViewSetup& view, const glm::dvec3& ambient,
                            double environment, const glm::dvec3& background, double cutoff,
                            const ShadowPlan& shadows) {
    FrameUniforms u{};
    u.projection = glm::mat4(view.projection);
    u.inverse_projection = glm::mat4(glm::inverse(view.projection));
    for (std::size_t k = 0; k < kLightKindCount; ++k) u.light_ranges[int(k)] = lights.ends[k];
    u.ambient = glm::vec4(glm::vec3(ambient), saturatedFloat(environment));
    u.viewport = glm::vec4(float(view.width), float(view.height), 1.0f / float(view.width),
                           1.0f / float(view.height));
    u.background = glm::vec4(glm::vec3(background), 0.0f);
    u.params = glm::vec4(float(cutoff), view.orthographic ? 1.0f : 0.0f, 0.0f, 0.0f);
    u.eye = glm::vec4(glm::vec3(view.eyeInShading()), 0.0f);
    if (!uniforms_) uniforms_ = gl::Buffer::create("frame uniforms", sizeof(u), nullptr, true);
    uniforms_.update(0, sizeof(u), &u);

    lights_.upload("light list", GL_RGBA32F, lights.lights.data(), lights.lights.size() * sizeof(GpuLight));
    reach_.upload("light reach spheres", GL_RGBA32F, lights.reach_spheres.data(),
                  lights.reach_spheres.size() * sizeof(glm::vec4));
    // The block is declared at its full size (kMaxShadowMaps records), so the buffer has it too:
    // a bound range smaller than the block is undefined behaviour in GL.
    const std::vector<glm::vec4>& records = shadows.records;
    if (!records.empty()) {
        if (!shadow_records_)
            shadow_records_ = gl::Buffer::create("shadow map records", kShadowBlockBytes, nullptr, true);
        std::uint32_t ends[4] = {0, 0, 0, 0};
        for (std::size_t k = 0; k < kLightKindCount; ++k) ends[k] = lights.casting_ends[k];
        shadow_records_.update(0, sizeof ends, ends);
        shadow_records_.update(16, std::min(records.size(), kShadowRecordsCapacity) * sizeof(glm::vec4), records.data());
    }
    const std::uint32_t zero[2] = {0, 0};
    if (!counters_) counters_ = gl::Buffer::create("pixel-light pair counters", sizeof zero, nullptr, true);
    counters_.update(0, sizeof zero, zero);
}

std::uint64_t FrameResources::evaluatedPairs() const {
    std::uint32_t words[2] = {0, 0};
    glGetNamedBufferSubData(counters_.id(), 0, sizeof words, words);
    return (std::uint64_t(words[1]) << 32) | words[0];
}

void FrameResources::bind(const SceneResources& scene, TargetPool& pool) const {
    pool.importTable(resource::kLights, lights_);
    pool.importTable(resource::kLightReach, reach_);
    pool.importTable(resource::kMaterials, scene.materials);
    uniforms_.bindBase(GL_UNIFORM_BUFFER, binding::kFrame);
    if (shadow_records_) shadow_records_.bindBase(GL_UNIFORM_BUFFER, binding::kShadowRecords);
    counters_.bindBase(GL_SHADER_STORAGE_BUFFER, binding::kCounters);
}

}  // namespace gbr
