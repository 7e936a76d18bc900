#include "render/frame_plan.h"

#include <sstream>

namespace gbr {

const char* strategyName(LightingStrategy s) {
    switch (s) {
        case LightingStrategy::Auto: return "auto";
        case LightingStrategy::Forward: return "forward";
        case LightingStrategy::DeferredNaive: return "deferred-naive";
    }
    return "?";
}

bool FramePlan::runs(const std::string& pass) const {
    for (const PlannedPass& p : passes)
        if (p.name == pass) return p.runs;
    return false;
}

static ShaderFeatures featuresOf(const Scene& scene, const LightList& lights, bool write_ids,
                                 bool write_terms) {
    ShaderFeatures f;
    f.directional = lights.per_type[std::size_t(LightType::Directional)] > 0;
    f.point = lights.per_type[std::size_t(LightType::Point)] > 0;
    f.spot = lights.per_type[std::size_t(LightType::Spot)] > 0;
    std::vector<bool> used(scene.materials.size(), false);
    for (const Instance& i : scene.instances) {
        const int m = i.material(scene.meshes);
        used[std::size_t(m < 0 ? 0 : m)] = true;
    }
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        if (!used[m]) continue;
        const Material& mat = scene.materials[m];
        f.specular |= mat.k_specular > 0.0 && (mat.specular_color.r > 0.0 || mat.specular_color.g > 0.0 ||
                                               mat.specular_color.b > 0.0);
        f.toon |= mat.model == ShadingModel::Toon;
        f.textures |= mat.base_texture.valid();
    }
    // No light reaches anything: no specular code either.
    if (lights.lights.empty()) f.specular = false;
    f.write_ids = write_ids;
    f.write_terms = write_terms;
    return f;
}

FramePlan planFrame(const Scene& scene, const RenderOptions& options, LightList lights) {
    FramePlan plan;
    // Auto: with the strategies built so far, deferred-naive is never slower than forward
    // once there is overdraw, and equal without it; tiled/clustered will join the choice.
    plan.strategy = options.strategy == LightingStrategy::Auto ? LightingStrategy::DeferredNaive
                                                              : options.strategy;
    plan.lights = std::move(lights);
    const bool ids = options.write_ids || options.dump;
    plan.features = featuresOf(scene, plan.lights, ids, options.dump);
    for (const Instance& i : scene.instances) {
        plan.triangles += scene.meshes[std::size_t(i.mesh)].triangle_count();
        const int m = i.material(scene.meshes);
        if (scene.materials[std::size_t(m < 0 ? 0 : m)].transparent()) ++plan.transparent_draws;
    }
    const bool deferred = plan.strategy != LightingStrategy::Forward;
    const std::string strategy = strategyName(plan.strategy);
    if (deferred) {
        plan.attachments = fullLayoutAttachments(ids);
        plan.gbuffer_bytes_per_pixel = totalBytesPerPixel(plan.attachments);
    }
    plan.passes.push_back({"geometry", deferred,
                           deferred ? "opaque surfaces into the G-buffer"
                                    : "strategy forward has no G-buffer"});
    plan.passes.push_back({"lighting", deferred,
                           deferred ? "strategy " + strategy + ", " +
                                          std::to_string(plan.lights.lights.size()) + " lights"
                                    : "strategy forward lights in the forward pass"});
    plan.passes.push_back({"forward-opaque", !deferred,
                           deferred ? "deferred strategy" : "strategy forward: every fragment loops over all lights"});
    if (plan.transparent_draws == 0) {
        plan.passes.push_back({"transparency", false, "no transparent material"});
    } else {
        plan.passes.push_back({"transparency", false,
                               "not implemented yet: " + std::to_string(plan.transparent_draws) +
                                   " transparent draw(s) rendered opaque"});
        plan.warnings.push_back(std::to_string(plan.transparent_draws) +
                                " transparent surface(s) rendered opaque: the transparency pass "
                                "is not implemented yet");
    }
    plan.passes.push_back({"outline", false,
                           scene.image.outline ? "outline requested, not implemented yet"
                                               : "no outline requested"});
    plan.passes.push_back({"tonemap", options.png_output,
                           options.png_output ? "PNG output" : "linear output, no tonemap"});
    return plan;
}

std::string FramePlan::explain() const {
    std::ostringstream out;
    out << "plan: strategy " << strategyName(strategy) << "\n";
    out << "passes:\n";
    for (const PlannedPass& p : passes)
        out << "  " << (p.runs ? "run " : "skip") << "  " << p.name << ": " << p.reason << "\n";
    if (attachments.empty()) {
        out << "g-buffer: none\n";
    } else {
        out << "g-buffer (" << gbuffer_bytes_per_pixel << " bytes/pixel):\n";
        for (const AttachmentInfo& a : attachments)
            out << "  " << a.name << " " << a.format << " " << a.bytes_per_pixel << " B\n";
    }
    out << "shader variant: " << features.describe() << "\n";
    const auto& n = lights.per_type;
    out << "lights: " << lights.total << " total, " << lights.lights.size() << " kept ("
        << n[0] << " directional, " << n[1] << " point, " << n[2] << " spot), "
        << lights.dropped_zero << " dropped for zero intensity, " << lights.dropped_outside
        << " dropped outside the view\n";
    out << "triangles: " << triangles << "\n";
    return out.str();
}

}  // namespace gbr
