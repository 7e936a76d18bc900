#include "render/frame_plan.h"

#include "passes/pass_graph.h"

#include <algorithm>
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

namespace {

std::string plural(std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// The shader variant, each flag with the reason it is compiled in or out (SPEC 5: light
// types absent, no specular, no textures are compiled out). The first material that needs
// a path is named, so a user can find what keeps it.
ShaderFeatures featuresOf(const Scene& scene, const LightList& lights, bool write_ids,
                          bool write_terms, bool disable_skips,
                          std::vector<ShaderPathDecision>& decisions) {
    ShaderFeatures f;
    auto decide = [&](bool& flag, const char* name, bool on, std::string why_on, std::string why_off) {
        flag = on || disable_skips;
        decisions.push_back({name, flag, on ? std::move(why_on)
                                            : disable_skips ? "forced on (RenderOptions::disable_skips)"
                                                            : std::move(why_off)});
    };
    const char* type_names[] = {"directional", "point", "spot"};
    bool* type_flags[] = {&f.directional, &f.point, &f.spot};
    for (std::size_t t = 0; t < 3; ++t) {
        const std::size_t n = lights.per_type[t];
        decide(*type_flags[t], type_names[t], n > 0,
               std::to_string(n) + " " + type_names[t] + " light" + (n == 1 ? "" : "s") + " kept",
               std::string("no ") + type_names[t] + " light kept");
    }
    std::vector<bool> used(scene.materials.size(), false);
    for (const Instance& i : scene.instances) {
        const int m = i.material(scene.meshes);
        used[std::size_t(m < 0 ? 0 : m)] = true;
    }
    const Material* specular = nullptr;
    const Material* toon = nullptr;
    const Material* textured = nullptr;
    const Material* emissive_textured = nullptr;
    const Material* normal_mapped = nullptr;
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        if (!used[m]) continue;
        const Material& mat = scene.materials[m];
        const glm::dvec3& cs = mat.specular_color;
        if (!specular && mat.k_specular > 0.0 && (cs.r > 0.0 || cs.g > 0.0 || cs.b > 0.0)) specular = &mat;
        if (!toon && mat.model == ShadingModel::Toon) toon = &mat;
        if (!textured && mat.base_texture.valid()) textured = &mat;
        if (!emissive_textured && mat.emissive_texture.valid()) emissive_textured = &mat;
        if (!normal_mapped && mat.normal_texture.valid()) normal_mapped = &mat;
    }
    auto named = [](const Material* m, const char* what) {
        return "material '" + (m ? m->name : std::string()) + "' " + what;
    };
    // No light reaches anything: no specular code either.
    decide(f.specular, "specular", specular && !lights.lights.empty(),
           named(specular, "has k_specular > 0"),
           specular ? "no light kept" : "no material has k_specular > 0 and a specular colour");
    decide(f.toon, "toon", toon, named(toon, "uses the toon model"), "no toon material");
    decide(f.textures, "textures", textured, named(textured, "samples a base texture"),
           "no material samples a base texture");
    decide(f.emissive_textures, "emissive-textures", emissive_textured,
           named(emissive_textured, "samples an emissive texture"),
           "no material samples an emissive texture");
    decide(f.normal_maps, "normal-maps", normal_mapped, named(normal_mapped, "has a normal map"),
           "no material has a normal map");
    decide(f.write_ids, "ids", write_ids, "object/primitive ids are read back",
           "nothing reads object/primitive ids");
    // Terms change only the extra attachments a dump reads, never the radiance; they stay
    // tied to dumps even with disable_skips (the attachments would not exist otherwise).
    f.write_terms = write_terms;
    decisions.push_back({"terms", write_terms,
                         write_terms ? "gbr dump reads the lighting terms" : "no dump reads the lighting terms"});
    return f;
}

// Everything a frame may run, in SPEC 5 order, each with what it reads and writes.
void declarePasses(PassGraph& graph, const Scene& scene, const RenderOptions& options,
                   const FramePlan& plan, bool deferred, bool emission_layer) {
    using namespace resource;
    const std::string strategy = strategyName(plan.strategy);
    graph.addInput(kOpaqueSurfaces, true);
    graph.addInput(kLights, true);
    graph.addInput(kTransparentSurfaces, plan.transparent_draws > 0 || options.disable_skips,
                   "no transparent material");
    graph.addInput(kOutlineRequest, scene.image.outline.has_value(), "no outline requested");

    std::vector<std::string> gbuffer = {kPosition, kNormal, kAlbedo, kIds, kDepth};
    std::vector<std::string> lighting_reads = {kPosition, kNormal, kAlbedo, kDepth, kLights};
    if (emission_layer) {
        gbuffer.insert(gbuffer.begin() + 3, kEmission);
        lighting_reads.insert(lighting_reads.begin() + 3, kEmission);
    }
    graph.addPass({"geometry", {kOpaqueSurfaces}, gbuffer}, deferred,
                  deferred ? "opaque and alpha-masked surfaces into the G-buffer"
                           : "strategy forward has no G-buffer");
    graph.addPass({"lighting", lighting_reads, {kRadiance, kTerms}}, deferred,
                  deferred ? "strategy " + strategy + ", " + plural(plan.lights.lights.size(), "light") +
                                 ", background pixels not lit"
                           : "strategy forward lights in the forward-opaque pass");
    graph.addPass({"forward-opaque", {kOpaqueSurfaces, kLights}, {kRadiance, kDepth}}, !deferred,
                  deferred ? "deferred strategy lights in the lighting pass"
                           : "strategy forward: every opaque fragment loops over all lights");
    graph.addPass({"transparency", {kTransparentSurfaces, kLights, kDepth, kRadiance}, {kRadiance}}, true,
                  plan.transparent_draws > 0
                      ? plural(plan.transparent_draws, "transparent draw") + ", sorted back to front, blended over"
                      : "forced on with nothing to draw (RenderOptions::disable_skips)");
    graph.addPass({"outline", {kOutlineRequest, kDepth, kNormal, kRadiance}, {kRadiance}}, true,
                  "outline requested: depth and normal discontinuities of the G-buffer");
    graph.addPass({"tonemap", {kRadiance}, {kPng}}, options.png_output,
                  options.png_output ? "PNG output" : "linear output, no tonemap");

    graph.addOutput(kRadiance);  // always read back
    if (options.png_output) graph.addOutput(kPng);
    // Ids: read back for dumps and coverage; with disable_skips allocated and written anyway.
    if (options.write_ids || options.dump || options.disable_skips) graph.addOutput(kIds);
    if (options.dump) {
        for (const char* r : {kPosition, kNormal, kAlbedo, kTerms}) graph.addOutput(r);
        if (emission_layer) graph.addOutput(kEmission);
    }
}

}  // namespace

FramePlan planFrame(const Scene& scene, const RenderOptions& options, LightList lights) {
    FramePlan plan;
    // Auto: with the strategies built so far, deferred-naive is never slower than forward
    // once there is overdraw, and equal without it; tiled/clustered will join the choice.
    plan.strategy = options.strategy == LightingStrategy::Auto ? LightingStrategy::DeferredNaive
                                                              : options.strategy;
    plan.lights = std::move(lights);
    for (const Instance& i : scene.instances) {
        plan.triangles += scene.meshes[std::size_t(i.mesh)].triangle_count();
        const int m = i.material(scene.meshes);
        if (scene.materials[std::size_t(m < 0 ? 0 : m)].transparent()) ++plan.transparent_draws;
    }
    const bool deferred = plan.strategy != LightingStrategy::Forward;
    const bool want_ids = options.write_ids || options.dump || options.disable_skips;
    plan.features = featuresOf(scene, plan.lights, want_ids, options.dump, options.disable_skips,
                               plan.shader_paths);

    PassGraph graph;
    declarePasses(graph, scene, options, plan, deferred, plan.features.emissive_textures);
    graph.compile();
    for (const GraphPass& p : graph.passes())
        plan.passes.push_back({p.declaration.name, p.runs, p.reason, p.declaration.reads,
                               p.declaration.writes});
    plan.live_resources = graph.liveResources();

    // The variant follows the graph: ids and terms are written only where something reads them.
    plan.features.write_ids = graph.live(resource::kIds);
    plan.features.write_terms = graph.live(resource::kTerms);
    if (graph.runs("geometry")) {
        plan.attachments = fullLayoutAttachments(plan.features.write_ids, plan.features.emissive_textures);
        plan.gbuffer_bytes_per_pixel = totalBytesPerPixel(plan.attachments);
    }
    plan.targets.push_back({"hdr radiance", "RGBA32F", 16});
    if (plan.features.write_terms)
        plan.targets.push_back({"hdr terms (ambient, diffuse, specular, emission, light count)",
                                "5 x RGBA32F", 5 * 16});
    if (!deferred) plan.targets.push_back({"forward depth", "DEPTH32F", 4});

    if (scene.image.outline && !graph.runs("outline"))
        plan.warnings.push_back("the outline needs a deferred lighting strategy (it reads the "
                                "G-buffer's depth and normals); strategy " +
                                std::string(strategyName(plan.strategy)) + " draws none");
    return plan;
}

std::string FramePlan::explain() const {
    auto list = [](const std::vector<std::string>& names) {
        std::string out;
        for (const std::string& n : names) out += (out.empty() ? "" : " ") + n;
        return out.empty() ? std::string("-") : out;
    };
    std::ostringstream out;
    out << "plan: strategy " << strategyName(strategy) << "\n";
    out << "passes:\n";
    for (const PlannedPass& p : passes) {
        out << "  " << (p.runs ? "run " : "skip") << "  " << p.name << ": " << p.reason << "\n";
        if (!p.runs) continue;
        std::vector<std::string> live, dropped;
        for (const std::string& w : p.writes)
            (std::find(live_resources.begin(), live_resources.end(), w) != live_resources.end() ? live : dropped)
                .push_back(w);
        out << "          reads " << list(p.reads) << " -> writes " << list(live);
        if (!dropped.empty()) out << " (not allocated, nothing reads: " << list(dropped) << ")";
        out << "\n";
    }
    out << "live resources: " << list(live_resources) << "\n";
    if (attachments.empty()) {
        out << "g-buffer: none\n";
    } else {
        out << "g-buffer (" << gbuffer_bytes_per_pixel << " bytes/pixel):\n";
        for (const AttachmentInfo& a : attachments)
            out << "  " << a.name << " " << a.format << " " << a.bytes_per_pixel << " B\n";
    }
    out << "other targets:\n";
    for (const AttachmentInfo& t : targets)
        out << "  " << t.name << " " << t.format << " " << t.bytes_per_pixel << " B\n";
    out << "shader variant: " << features.describe() << "\n";
    for (const ShaderPathDecision& d : shader_paths)
        out << "  " << (d.compiled ? "in " : "out") << "  " << d.name << ": " << d.reason << "\n";
    const auto& n = lights.per_type;
    out << "lights: " << lights.total << " total, " << lights.lights.size() << " kept ("
        << n[0] << " directional, " << n[1] << " point, " << n[2] << " spot), "
        << lights.dropped_zero << " dropped for zero intensity, " << lights.dropped_outside
        << " dropped outside the view\n";
    out << "triangles: " << triangles << "\n";
    return out.str();
}

}  // namespace gbr
