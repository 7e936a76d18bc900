#include "cli/stats_json.h"

#include "util/atomic_file.h"

#include <nlohmann/json.hpp>

namespace gbr::cli {

Result<void> writeStatsJson(const std::string& path, const GlInfo& gl, const FrameResult& frame,
                            int samples) {
    using nlohmann::json;
    const FramePlan& plan = frame.plan;
    json passes = json::array();
    for (const PlannedPass& p : plan.passes) {
        json entry = {{"name", p.name}, {"runs", p.runs}, {"reason", p.reason},
                      {"reads", p.reads}, {"writes", p.writes}};
        for (const PassTiming& t : frame.timings)
            if (t.pass == p.name) entry["ms"] = t.ms;
        passes.push_back(entry);
    }
    json timings = json::object();
    for (const PassTiming& t : frame.timings) timings[t.pass] = t.ms;
    json attachments = json::array();
    for (const TargetInfo& a : plan.attachments)
        attachments.push_back(
            {{"name", a.name}, {"format", a.format}, {"bytes_per_pixel", a.bytes_per_pixel}, {"bytes", a.bytes}});
    json targets = json::array();
    for (const TargetInfo& t : plan.targets)
        targets.push_back({{"name", t.name}, {"format", t.format}, {"bytes_per_pixel", t.bytes_per_pixel},
                           {"bytes", t.bytes}, {"frame_relative", t.frame_relative}});
    // Every shader path of the variant, compiled in or out, with the reason (SPEC 5's skips).
    json shader_paths = json::array();
    for (const ShaderPathDecision& d : plan.shader_paths)
        shader_paths.push_back({{"name", d.name}, {"compiled", d.compiled}, {"reason", d.reason}});
    json lights = {{"total", plan.lights.total}, {"after_culling", plan.lights.lights.size()}};
    for (const LightKind& kind : kLightKinds) lights[kind.name] = plan.lights.count(kind.type);
    lights["dropped_zero_intensity"] = plan.lights.dropped_zero;
    lights["dropped_outside_view"] = plan.lights.dropped_outside;
    json stats = {
        {"backend", gl.backend},
        {"gl_version", gl.version},
        {"gl_renderer", gl.renderer},
        {"image", {{"width", frame.radiance.width}, {"height", frame.radiance.height}}},
        {"samples", samples},
        {"strategy", strategyName(plan.strategy)},
        {"strategy_reason", plan.strategy_reason},
        {"pass_ms", timings},
        {"frame_ms", frame.total_ms},
        {"upload_ms", frame.upload_ms},
        {"target_bytes", frame.target_bytes},
        {"passes", passes},
        {"shader_variant", plan.features.defines()},
        {"shader_paths", shader_paths},
        {"live_resources", plan.live_resources},
        {"targets", targets},
        {"gbuffer", {{"bytes_per_pixel", plan.gbuffer_bytes_per_pixel}, {"attachments", attachments}}},
        {"lights", lights},
        {"cutoff", {{"eps", plan.cutoff.eps},
                    {"limited_lights", plan.cutoff.limited_lights},
                    {"reflectance", plan.cutoff.reflectance},
                    {"max_error", plan.cutoff.max_error()}}},
        {"covered_pixels", frame.covered_pixels},
        {"pixel_light_pairs", frame.pixel_light_pairs},
        {"evaluated_pixel_light_pairs", frame.pixel_light_pairs},
        {"light_lists", {{"culling", frame.culling.cells > 0 ? cullingName(frame.culling.culling) : "none"},
                         {"cells", frame.culling.cells},
                         {"listed_pairs", frame.culling.listed_pairs},
                         {"average_per_occupied_cell", frame.culling.average_list},
                         {"max_per_cell", frame.culling.max_list}}},
        {"triangles", plan.triangles},
        // SPEC 4.5: the maps of this frame and how many it re-rendered (the others were cached);
        // their time is pass_ms' shadow-maps.
        {"shadows", {{"maps", plan.shadow_maps.maps.size()},
                     {"maps_rendered", frame.shadows.maps_rendered},
                     {"layers_rendered", frame.shadows.layers_rendered},
                     {"bytes", plan.shadow_maps.bytes()}}},
    };
    const std::string text = stats.dump(2) + "\n";
    return writeFileAtomically(path, text);
}

}  // namespace gbr::cli
