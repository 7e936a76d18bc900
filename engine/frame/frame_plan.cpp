#include "frame/frame_plan.h"

#include "frame/strategy_choice.h"
#include "scene/shadow_mode.h"
#include "util/outline_rule.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace gbr {

const char* strategyName(LightingStrategy s) {
    switch (s) {
        case LightingStrategy::Auto: return "auto";
        case LightingStrategy::Forward: return "forward";
        case LightingStrategy::DeferredNaive: return "deferred-naive";
        case LightingStrategy::Volumes: return "volumes";
        case LightingStrategy::Tiled: return "tiled";
        case LightingStrategy::Clustered: return "clustered";
    }
    return "?";
}

std::optional<LightingStrategy> strategyFromName(std::string_view name) {
    if (name == "auto") return LightingStrategy::Auto;
    for (LightingStrategy s : kStrategies)
        if (name == strategyName(s)) return s;
    return std::nullopt;
}

bool strategyUsesGBuffer(LightingStrategy s) { return s != LightingStrategy::Forward; }

const char* cullingName(LightCulling c) {
    switch (c) {
        case LightCulling::Auto: return "auto";
        case LightCulling::Cpu: return "cpu";
        case LightCulling::Gpu: return "gpu";
    }
    return "?";
}

std::optional<LightCulling> cullingFromName(std::string_view name) {
    for (LightCulling c : {LightCulling::Auto, LightCulling::Cpu, LightCulling::Gpu})
        if (name == cullingName(c)) return c;
    return std::nullopt;
}

bool FramePlan::runs(const std::string& pass) const {
    for (const PlannedPass& p : passes)
        if (p.name == pass) return p.runs;
    throw std::logic_error("frame plan: unknown pass '" + pass + "'");
}

namespace {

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
    for (const LightKind& kind : kLightKinds) {
        const std::size_t n = lights.count(kind.type);
        decide(f.*lightKindFlag(kind.type), kind.name, n > 0,
               std::to_string(n) + " " + kind.name + " light" + (n == 1 ? "" : "s") + " kept",
               std::string("no ") + kind.name + " light kept");
    }
    const std::size_t looped = lights.lights.size();
    decide(f.long_light_loops, "long-light-loops", looped > kPlainLightLoopLimit,
           std::to_string(looped) + " lights a pixel may loop over, more than " +
               std::to_string(kPlainLightLoopLimit) + " (llvmpipe's loop limit)",
           "at most " + std::to_string(kPlainLightLoopLimit) + " lights a pixel loops over");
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
    const Material* metallic_roughness = nullptr;
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        if (!used[m]) continue;
        const Material& mat = scene.materials[m];
        const glm::dvec3& cs = mat.specular_color;
        if (!specular && mat.k_specular > 0.0 && (cs.r > 0.0 || cs.g > 0.0 || cs.b > 0.0)) specular = &mat;
        if (!toon && mat.model == ShadingModel::Toon) toon = &mat;
        if (!textured && mat.base_texture.valid()) textured = &mat;
        if (!emissive_textured && mat.emissive_texture.valid()) emissive_textured = &mat;
        if (!normal_mapped && mat.normal_texture.valid()) normal_mapped = &mat;
        if (!metallic_roughness && mat.metallic_roughness_texture.valid()) metallic_roughness = &mat;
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
    decide(f.metallic_roughness_textures, "metallic-roughness-textures", metallic_roughness,
           named(metallic_roughness, "samples a metallicRoughness texture (Phong terms per pixel)"),
           "no material samples a metallicRoughness texture");
    decide(f.write_ids, "ids", write_ids, "object/primitive ids are read back",
           "nothing reads object/primitive ids");
    // Terms change only the extra attachments a dump reads, never the radiance; they stay
    // tied to dumps even with disable_skips (the attachments would not exist otherwise).
    f.write_terms = write_terms;
    decisions.push_back({"terms", write_terms,
                         write_terms ? "gbr dump reads the lighting terms" : "no dump reads the lighting terms"});
    // Decided by planFrameShadows, once the maps are planned: a lookup without a map changes
    // nothing, so disable_skips does not force it on.
    decisions.push_back({"shadows", false, "no kept light casts a shadow"});
    // Decided by the graph (recordGraph): where the lighting pass writes the display image.
    decisions.push_back({"encode-display", false, "the lighting pass writes the HDR radiance"});
    return f;
}

}  // namespace

FramePlan decideFrame(const Scene& scene, const RenderOptions& options, LightList lights) {
    FramePlan plan;
    plan.layout = options.gbuffer;
    plan.lights = std::move(lights);
    plan.cutoff = cutoffBound(scene, options.cutoff);
    if (options.strategy == LightingStrategy::Auto) {
        const StrategyChoice choice = chooseStrategy(plan.lights, scene.image.width, scene.image.height);
        plan.strategy = choice.strategy;
        plan.strategy_reason = "auto: " + choice.reason;
    } else {
        plan.strategy = options.strategy;
        plan.strategy_reason = "asked for (--lighting)";
    }
    for (const Instance& i : scene.instances) {
        plan.triangles += scene.meshes[std::size_t(i.mesh)].triangle_count();
        const int m = i.material(scene.meshes);
        if (scene.materials[std::size_t(m < 0 ? 0 : m)].transparent()) ++plan.transparent_draws;
    }
    const bool want_ids = options.write_ids || options.dump || options.disable_skips;
    plan.features = featuresOf(scene, plan.lights, want_ids, options.dump, options.disable_skips,
                               plan.shader_paths);
    plan.features.gbuffer = options.gbuffer;
    // The outline pass caps its width (util/outline_rule.h); say so rather than draw a
    // narrower outline than asked without a word.
    if (scene.image.outline && outlineWidthClamped(scene.image.outline->width_px)) {
        std::ostringstream w;
        w << "outline width_px " << scene.image.outline->width_px << " is drawn " << kMaxOutlineWidthPx
          << " px wide, the most the outline pass draws (each pixel of width costs 8 more G-buffer "
             "reads per pixel)";
        plan.warnings.push_back(w.str());
    }
    plan.shadow_casters = shadowCastingLights(scene);
    return plan;
}

void planFrameShadows(FramePlan& plan, std::span<const Light> lights, const ViewSetup& view, const SceneBox& box,
                      std::size_t budget_bytes) {
    plan.shadow_maps = planShadowMaps(lights, plan.lights, view, box, budget_bytes);
    // Never silently: a light the budget shrank or left without a map is named.
    std::vector<std::size_t> smaller, none, past_limit;
    for (const ShadowBudgetCut& c : plan.shadow_maps.cuts)
        (c.map_limit ? past_limit : c.given > 0 ? smaller : none).push_back(c.scene_light);
    const std::string budget = "--shadow-budget " + std::to_string(budget_bytes >> 20) + " MB";
    if (!smaller.empty())
        plan.warnings.push_back(namedLights(smaller) +
                                (smaller.size() == 1 ? " gets a smaller shadow map" : " get smaller shadow maps") +
                                " than asked, to fit " + budget + " (--explain lists the sizes)");
    if (!none.empty())
        plan.warnings.push_back(namedLights(none) + (none.size() == 1 ? " casts" : " cast") + " no shadow: " +
                                (none.size() == 1 ? "its map does" : "their maps do") + " not fit " + budget);
    if (!past_limit.empty())
        plan.warnings.push_back(namedLights(past_limit) + (past_limit.size() == 1 ? " casts" : " cast") +
                                " no shadow: a frame has at most " + std::to_string(kMaxShadowMaps) +
                                " shadow maps (their records fill one uniform block)");
    if (plan.shadow_maps.empty()) return;
    plan.features.shadows = true;
    // The casting lights come first in each kind's run (lighting/light_list.h): a run that
    // ends past its casting lights holds lights that cast none.
    for (std::size_t k = 0; k < kLightKindCount; ++k)
        if (plan.lights.casting_ends[k] < plan.lights.ends[k]) plan.features.unshadowed = true;
    // A perspective map covers a cone of at most 85 degrees (frame/shadow_plan.cpp).
    std::vector<std::size_t> wide;
    for (const ShadowMap& m : plan.shadow_maps.maps)
        if (m.kind == ShadowMapKind::Perspective && lights[m.scene_light].cutoff_deg > kMaxSpotMapHalfAngleDeg)
            wide.push_back(m.scene_light);
    if (!wide.empty())
        plan.warnings.push_back(namedLights(wide) + (wide.size() == 1 ? " has a cone" : " have cones") +
                                " wider than a shadow map covers (85 degrees from the axis): light beyond 85 "
                                "degrees casts no shadow");
    const std::size_t n = plan.shadow_maps.maps.size();
    for (ShaderPathDecision& d : plan.shader_paths)
        if (d.name == "shadows")
            d = {"shadows", true, std::to_string(n) + " kept light" + (n == 1 ? " casts a shadow" : "s cast shadows")};
}

void recordGraph(FramePlan& plan, const PassGraph& graph, int width, int height) {
    plan.passes.clear();
    for (const GraphPass& p : graph.passes())
        plan.passes.push_back({p.declaration.name, p.runs, p.reason, p.declaration.reads,
                               p.declaration.writes});
    plan.live_resources = graph.liveResources();

    const GBufferLayout& layout = gbufferLayout(plan.layout);
    auto isGBuffer = [&](const std::string& resource) {
        return std::any_of(layout.attachments.begin(), layout.attachments.end(),
                           [&](const GBufferAttachment& a) { return a.resource() == resource; });
    };
    // The variant follows the graph: ids and terms are written only where something reads them.
    plan.features.write_ids = graph.live(layout.attachment("ids").resource());
    plan.features.write_terms = graph.live(resource::kTerms);
    plan.features.encode_display = std::any_of(graph.passes().begin(), graph.passes().end(), [](const GraphPass& p) {
        const auto& writes = p.declaration.writes;
        return p.runs && p.declaration.name == "lighting" &&
               std::find(writes.begin(), writes.end(), resource::kDisplayColor) != writes.end();
    });
    for (ShaderPathDecision& d : plan.shader_paths) {
        if (d.name == "encode-display" && plan.features.encode_display) {
            d.compiled = true;
            d.reason = "the frame ends with the display image and nothing after lighting reads the radiance";
        }
        if (d.name == "ids" && d.compiled && !plan.features.write_ids) {
            d.compiled = false;
            d.reason = "no pass that runs writes the G-buffer";
        }
        if (d.name == "terms" && d.compiled && !plan.features.write_terms) {
            d.compiled = false;
            d.reason = "no pass that runs writes the lighting terms";
        }
    }
    plan.attachments.clear();
    plan.targets.clear();
    plan.gbuffer_bytes_per_pixel = 0;
    // G-buffer attachments in the layout's order (depth last), then the other targets in
    // the order the graph creates them.
    const bool geometry_runs = graph.runs("geometry");
    if (geometry_runs)
        for (const GBufferAttachment& a : layout.attachments)
            if (std::find(graph.allocatedResources().begin(), graph.allocatedResources().end(), a.resource()) !=
                graph.allocatedResources().end()) {
                plan.attachments.push_back({a.name, pixelFormatName(a.format), pixelFormatBytes(a.format),
                                            std::size_t(pixelFormatBytes(a.format)) * std::size_t(width) *
                                                std::size_t(height)});
                plan.gbuffer_bytes_per_pixel += pixelFormatBytes(a.format);
            }
    for (const std::string& r : graph.allocatedResources()) {
        const ResourceDesc* desc = graph.descriptor(r);
        if (!desc || (geometry_runs && isGBuffer(r))) continue;
        const bool relative = isFrameRelative(*desc);
        plan.targets.push_back({r, describeResource(*desc), relative ? int(resourceBytes(*desc, 1, 1)) : 0,
                                resourceBytes(*desc, width, height), relative});
    }
}

std::string FramePlan::explain() const {
    auto list = [](const std::vector<std::string>& names) {
        std::string out;
        for (const std::string& n : names) out += (out.empty() ? "" : " ") + n;
        return out.empty() ? std::string("-") : out;
    };
    std::ostringstream out;
    out << "plan: strategy " << strategyName(strategy) << " (" << strategy_reason << "), g-buffer "
        << gbufferLayoutName(layout) << "\n";
    out << "passes:\n";
    for (const PlannedPass& p : passes) {
        out << "  " << (p.runs ? "run " : "skip") << "  " << p.name << ": " << p.reason << "\n";
        if (!p.runs) continue;
        std::vector<std::string> live, internal, dropped;
        auto allocated = [&](const std::string& w) {
            return std::any_of(targets.begin(), targets.end(), [&](const TargetInfo& t) { return t.name == w; });
        };
        for (const std::string& w : p.writes)
            (std::find(live_resources.begin(), live_resources.end(), w) != live_resources.end() ? live
             : allocated(w)                                                                     ? internal
                                                                                                : dropped)
                .push_back(w);
        out << "          reads " << list(p.reads) << " -> writes " << list(live);
        // Created and used by the pass alone (the light volumes' depth copy and buffers).
        if (!internal.empty()) out << " (its own: " << list(internal) << ")";
        if (!dropped.empty()) out << " (not allocated, nothing reads: " << list(dropped) << ")";
        out << "\n";
    }
    out << "live resources: " << list(live_resources) << "\n";
    if (attachments.empty()) {
        out << "g-buffer: none\n";
    } else {
        out << "g-buffer (" << gbuffer_bytes_per_pixel << " bytes/pixel):\n";
        for (const TargetInfo& a : attachments)
            out << "  " << a.name << " " << a.format << " " << a.bytes_per_pixel << " B\n";
    }
    out << "other targets:\n";
    for (const TargetInfo& t : targets) {
        out << "  " << t.name << " " << t.format << " ";
        if (t.frame_relative) out << t.bytes_per_pixel << " B";
        else out << t.bytes << " B (fixed size)";
        out << "\n";
    }
    std::size_t total = 0;
    for (const TargetInfo& t : attachments) total += t.bytes;
    for (const TargetInfo& t : targets) total += t.bytes;
    out << "target bytes at this size: " << total << "\n";
    out << "shader variant: " << features.describe() << "\n";
    for (const ShaderPathDecision& d : shader_paths)
        out << "  " << (d.compiled ? "in " : "out") << "  " << d.name << ": " << d.reason << "\n";
    out << "lights: " << lights.total << " total, " << lights.lights.size() << " kept (";
    for (const LightKind& kind : kLightKinds)
        out << (kind.type == kLightKinds.front().type ? "" : ", ") << lights.count(kind.type) << " " << kind.name;
    out << "), "
        << lights.dropped_zero << " dropped for zero intensity, " << lights.dropped_outside
        << " dropped outside the view\n";
    out << "shadows: ";
    if (shadow_casters.empty()) {
        out << "no light casts one\n";
    } else {
        static const char* const kKindNames[] = {"spot, perspective", "point, cube", "directional, orthographic"};
        const std::size_t n = shadow_maps.maps.size();
        out << namedLights(shadow_casters) << (shadow_casters.size() == 1 ? " casts" : " cast") << " one, " << n
            << " kept with a map";
        if (n > 0)
            out << " (" << shadow_maps.layers.size() << " layers of " << shadow_maps.array_size << " x "
                << shadow_maps.array_size << " R32F, " << shadow_maps.bytes() << " B with the depth buffer)";
        out << "\n";
        for (const ShadowMap& m : shadow_maps.maps) {
            out << "  light " << m.scene_light << ": " << kKindNames[int(m.kind)] << " " << m.size << " x " << m.size
                << (m.kind == ShadowMapKind::Cube ? " x 6 faces" : "") << ", "
                << (m.filter == ShadowFilter::Hard ? std::string("hard")
                                                   : "pcf " + std::to_string(m.taps) + " x " + std::to_string(m.taps));
            for (const ShadowBudgetCut& c : shadow_maps.cuts)
                if (c.scene_light == m.scene_light) out << " (asked " << c.asked << ": the shadow budget)";
            out << "\n";
        }
        for (const ShadowBudgetCut& c : shadow_maps.cuts)
            if (c.map_limit)
                out << "  light " << c.scene_light << ": no map (asked " << c.asked << "; " << kMaxShadowMaps
                    << " maps, the most a frame has, are given)\n";
            else if (c.given == 0)
                out << "  light " << c.scene_light << ": no map (asked " << c.asked << "; the shadow budget of "
                    << (shadow_maps.budget_bytes >> 20) << " MB is spent)\n";
    }
    if (cutoff.eps > 0.0)
        out << "cutoff " << cutoff.eps << ": limits " << cutoff.limited_lights
            << " light" << (cutoff.limited_lights == 1 ? "" : "s")
            << "; a pixel may lose up to EPS x R x the lights culled there (R = " << cutoff.reflectance
            << "), at most " << cutoff.max_error() << " in linear radiance (--cutoff 0 is exact)\n";
    else
        out << "cutoff 0: exact, no light is culled by distance\n";
    out << "triangles: " << triangles << "\n";
    return out.str();
}

}  // namespace gbr
