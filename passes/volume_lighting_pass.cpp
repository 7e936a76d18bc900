#include "passes/volume_lighting_pass.h"

#include "frame/gbuffer_layout.h"
#include "lighting/light_volumes.h"
#include "passes/bindings.h"
#include "passes/frame_context.h"
#include "passes/lighting_pass.h"
#include "passes/pass_state.h"
#include "passes/shadow_pass.h"
#include "passes/target_pool.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>

namespace gbr {

namespace {

// The dump's term layers the volumes blend into.
constexpr int kDiffuseTermLayer = dumpTermLayer("diffuse");
constexpr int kSpecularTermLayer = dumpTermLayer("specular");
static_assert(kDiffuseTermLayer >= 0 && kSpecularTermLayer >= 0);

// Mirrors light_volume.vert's VolumeInstance (std430).
struct GpuVolume {
    glm::mat4 model;
    glm::uvec4 light;
};
static_assert(sizeof(GpuVolume) == 80);

// The frame's volumes, grouped by shape for one instanced draw each.
struct VolumeDraws {
    std::vector<GpuVolume> instances;  // spheres, then cones, then everywhere
    std::array<std::size_t, 3> counts{};  // spheres, cones, everywhere
    std::size_t none = 0;                 // lights that reach nothing: not drawn
};

VolumeDraws volumeDraws(const LightList& lights, const glm::dmat4& projection) {
    std::array<std::vector<GpuVolume>, 3> by_shape;
    VolumeDraws out;
    for (std::size_t i = lights.unboundedEnd(); i < lights.bounds.size(); ++i) {
        const LightVolume v = lightVolume(lights.bounds[i], std::uint32_t(i), projection);
        const GpuVolume g{glm::mat4(v.model), glm::uvec4(v.light, 0u, 0u, 0u)};
        switch (v.shape) {
            case VolumeShape::Sphere: by_shape[0].push_back(g); break;
            case VolumeShape::Cone: by_shape[1].push_back(g); break;
            case VolumeShape::Everywhere: by_shape[2].push_back(g); break;
            case VolumeShape::None: ++out.none; break;
        }
    }
    for (std::size_t s = 0; s < 3; ++s) {
        out.counts[s] = by_shape[s].size();
        out.instances.insert(out.instances.end(), by_shape[s].begin(), by_shape[s].end());
    }
    return out;
}

std::vector<glm::vec4> proxyVertices() {
    std::vector<glm::vec4> out;
    for (const auto* mesh : {&unitSphereProxy(), &unitConeProxy()})
        for (const glm::dvec3& v : *mesh) out.emplace_back(glm::vec3(v), 1.0f);
    return out;
}

std::string plural(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

void addLightVolumePass(PassGraph& graph, const FrameContext& frame) {
    const GBufferLayout& layout = gbufferLayout(frame.plan.layout);
    const auto present = layout.present(frame.plan.features.write_ids, frame.plan.features.emissive_textures);
    std::vector<std::string> reads;
    for (const GBufferAttachment& a : present)
        if (a.unit >= 0 || a.location < 0) reads.push_back(a.resource());  // sampled, or copied
    reads.insert(reads.end(), {resource::kLights, resource::kLightReach, resource::kMaterials});
    addShadowReads(reads, frame);
    const bool terms = frame.options.dump;
    auto draws = std::make_shared<const VolumeDraws>(volumeDraws(frame.plan.lights, frame.view.projection));
    auto vertices = std::make_shared<const std::vector<glm::vec4>>(proxyVertices());
    std::string reason = plural(draws->counts[0], "sphere", "spheres") + " (point lights, wide spots) and " +
                         plural(draws->counts[1], "cone", "cones") + " (spot lights)";
    if (draws->counts[2] > 0)
        reason += ", " + plural(draws->counts[2], "unbounded light", "unbounded lights") + " as fullscreen triangles";
    if (draws->none > 0) reason += ", " + plural(draws->none, "light", "lights") + " reaching nothing skipped";
    reason += ": back faces depth-tested against the G-buffer depth (correct with the eye inside a volume or a "
              "volume across the near or far plane), each covered pixel shades that light once, added, sums saturated at the largest float";
    PassDeclaration pass{
        .name = kLightVolumesPass,
        .reads = reads,
        .writes = {resource::kVolumeDepth, resource::kVolumeVertices, resource::kVolumeInstances},
        .creates = {{resource::kVolumeDepth, TextureDesc{PixelFormat::Depth32F}},
                    {resource::kVolumeVertices, BufferDesc{sizeof(glm::vec4), vertices->size()}},
                    {resource::kVolumeInstances,
                     BufferDesc{sizeof(GpuVolume), std::max<std::size_t>(draws->instances.size(), 1)}}},
        .enabled = true,
        .reason = "strategy volumes: " + reason,
    };
    // Each light's volume adds into the lit image (and the dump's diffuse and specular terms).
    pass.modifies.push_back({resource::kRadiance, versionName(resource::kRadiance, kLightVolumesPass)});
    if (terms) pass.modifies.push_back({resource::kTerms, versionName(resource::kTerms, kLightVolumesPass)});
    pass.execute = [&frame, present, draws, vertices](PassResources& res) -> Result<void> {
        ShaderFeatures features = frame.plan.features;
        features.light_lists = 0;
        features.tile_size = 0;
        features.textures = false;  // textures were sampled by the geometry pass
        features.write_ids = false;
        features.write_terms = frame.options.dump && res.has(resource::kTerms);
        auto program = frame.programs->get("light_volume.vert", "light_volume.frag", features);
        if (!program) return std::unexpected(program.error());
        bindShadowMaps(res, frame);
        const int w = res.width(), h = res.height();
        // The depth test needs the G-buffer depth as an attachment while the decode samples it:
        // a copy avoids the feedback loop.
        glCopyImageSubData(res.texture(kDepthAttachment).id(), GL_TEXTURE_2D, 0, 0, 0, 0,
                           res.texture(resource::kVolumeDepth).id(), GL_TEXTURE_2D, 0, 0, 0, 0, w, h, 1);
        const gl::Buffer& vertex_buffer = res.buffer(resource::kVolumeVertices);
        const gl::Buffer& instance_buffer = res.buffer(resource::kVolumeInstances);
        vertex_buffer.update(0, vertices->size() * sizeof(glm::vec4), vertices->data());
        if (!draws->instances.empty())
            instance_buffer.update(0, draws->instances.size() * sizeof(GpuVolume), draws->instances.data());
        std::vector<std::string> colors = {resource::kRadiance};
        if (features.write_terms) colors.push_back(resource::kTerms);
        auto fb = res.framebuffer(colors, resource::kVolumeDepth);
        if (!fb) return std::unexpected(fb.error());
        (*fb)->bind();
        // Reversed-Z: the surface is in front of (or on) the back face where its depth is >= the
        // face's. Clamping puts faces beyond the far plane at 0 (every surface in front) and
        // faces between the eye and the near plane at 1 (no surface in front).
        applyPassState({.depth_test = true, .depth_func = GL_LEQUAL, .depth_write = false, .blend_add = true,
                        .depth_clamp = true, .viewport_width = w, .viewport_height = h});
        for (const GBufferAttachment& a : present)
            if (a.unit >= 0) res.texture(a.resource()).bind(GLuint(a.unit));
        vertex_buffer.bindBase(GL_SHADER_STORAGE_BUFFER, binding::kVolumeVertices);
        instance_buffer.bindBase(GL_SHADER_STORAGE_BUFFER, binding::kVolumeInstances);
        const gl::Program& p = **program;
        p.use();
        frame.fullscreen->bind();  // attribute-less: the vertices come from the storage buffer
        const std::size_t sphere_vertices = unitSphereProxy().size();
        const std::array<std::size_t, 3> first_vertex = {0, sphere_vertices, 0};
        const std::array<std::size_t, 3> vertex_count = {sphere_vertices, unitConeProxy().size(), 3};
        std::size_t first_instance = 0;
        for (std::size_t shape = 0; shape < 3; ++shape) {
            const std::size_t count = draws->counts[shape];
            if (count > 0) {
                // Back faces only: a closed convex proxy covers each pixel with one back face.
                // The fullscreen triangle faces the camera: drawn unculled.
                applyFaceCulling(shape < 2 ? FaceCulling::Front : FaceCulling::None);
                p.set("u_first_vertex", unsigned(first_vertex[shape]));
                p.set("u_first_instance", unsigned(first_instance));
                p.set("u_everywhere", shape == 2 ? 1 : 0);
                glDrawArraysInstanced(GL_TRIANGLES, 0, GLsizei(vertex_count[shape]), GLsizei(count));
            }
            first_instance += count;
        }
        applyFaceCulling(FaceCulling::None);
        // Sums past the largest float saturate at it, as every other strategy's do.
        auto saturate = frame.programs->getCompute("saturate_radiance.comp", features);
        if (!saturate) return std::unexpected(saturate.error());
        const gl::Program& s = **saturate;
        s.set("u_size", glm::uvec2(unsigned(w), unsigned(h)));
        std::vector<const gl::Texture2D*> blended = {&res.texture(resource::kRadiance)};
        if (features.write_terms)
            for (int layer : {kDiffuseTermLayer, kSpecularTermLayer}) blended.push_back(&res.texture(resource::kTerms, layer));
        // The blended sums are complete before the first dispatch reads them; what the passes
        // after read (sampling, framebuffers, readback) waits for the last one.
        glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        constexpr GLbitfield kAfterSaturate = GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                                              GL_PIXEL_BUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                                              GL_SHADER_IMAGE_ACCESS_BARRIER_BIT;
        for (std::size_t i = 0; i < blended.size(); ++i) {
            glBindImageTexture(0, blended[i]->id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
            s.dispatch(unsigned(w + 7) / 8, unsigned(h + 7) / 8, 1, i + 1 == blended.size() ? kAfterSaturate : 0);
        }
        glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
        return {};
    };
    graph.addPass(std::move(pass));
}

}  // namespace

void addVolumePasses(PassGraph& graph, const FrameContext& frame) {
    addDeferredLightingPass(graph, frame, 0, false);
    addLightVolumePass(graph, frame);
}

}  // namespace gbr
