#include "passes/frame_resources.h"

#include "passes/bindings.h"

#include <span>

namespace gbr {

FrameResources FrameResources::upload(const LightList& lights, const ViewSetup& view,
                                      const Scene& scene, double cutoff) {
    FrameUniforms u{};
    u.projection = glm::mat4(view.projection);
    u.inverse_projection = glm::mat4(glm::inverse(view.projection));
    u.light_ranges = glm::uvec4(lights.directional_end, lights.point_end, lights.spot_end, 0u);
    u.ambient = glm::vec4(glm::vec3(scene.ambient), 0.0f);
    u.viewport = glm::vec4(float(view.width), float(view.height), 1.0f / float(view.width),
                           1.0f / float(view.height));
    u.background = glm::vec4(glm::vec3(scene.image.background), 0.0f);
    u.params = glm::vec4(float(cutoff), view.orthographic ? 1.0f : 0.0f, 0.0f, 0.0f);
    FrameResources f;
    f.lights = gl::Buffer::fromSpan("light list", std::span<const GpuLight>(lights.lights));
    f.uniforms = gl::Buffer::create("frame uniforms", sizeof(u), &u);
    return f;
}

void FrameResources::bind(const SceneResources& scene) const {
    lights.bindBase(GL_SHADER_STORAGE_BUFFER, binding::kLights);
    scene.materials.bindBase(GL_SHADER_STORAGE_BUFFER, binding::kMaterials);
    uniforms.bindBase(GL_UNIFORM_BUFFER, binding::kFrame);
}

}  // namespace gbr
