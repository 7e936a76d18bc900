#include "cli/bench_output.h"

#include "util/atomic_file.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace gbr::cli {

namespace {

// A number bench.json holds as null because it was not finite: an identical pair's PSNR is
// +inf, a relative RMSE over no signal NaN; the CSV spells them as printf would.
double numberOr(const nlohmann::json& value, double otherwise) {
    return value.is_number() ? value.get<double>() : otherwise;
}

std::string passList(const nlohmann::json& pass_ms) {
    std::string out;
    for (const auto& [pass, ms] : pass_ms.items()) {
        char item[128];
        std::snprintf(item, sizeof item, "%s=%f", pass.c_str(), ms.get<double>());
        out += (out.empty() ? "" : ";") + std::string(item);
    }
    return out;
}

}  // namespace

// The strategy as a row names it: tiled/cpu or tiled/gpu where --strategies named the culling.
static std::string strategyColumn(const nlohmann::json& r) {
    std::string out = r.at("strategy").get<std::string>();
    if (r.value("culling_axis", false)) out += "/" + r.value("culling", std::string());
    return out;
}

std::string benchCsv(const nlohmann::json& rows) {
    std::string csv = "strategy,layout,cutoff,lights,skipped,median_ms,min_ms,max_ms,readback_ms,noisy,evaluated_pairs,oracle_pairs,"
                      "efficiency,gbuffer_bytes_per_pixel,target_bytes,auto_choice,relative_rmse,max_abs,psnr_db,"
                      "pixels_over_one_step,passes";
    // A sweep over shadow map size and filter (SPEC 9) adds its axes and its error column;
    // other runs keep the columns above.
    bool shadow_axes = false;
    for (const nlohmann::json& r : rows) shadow_axes = shadow_axes || r.contains("shadow_map");
    csv += shadow_axes ? ",shadow_map,shadow_filter,shadow_misclassified,shadow_misclassified_outside_band" : "";
    // --shadowed-spots: the maps drawn per frame and the shadow-map pass's ms per map.
    bool map_costs = false;
    for (const nlohmann::json& r : rows) map_costs = map_costs || r.contains("shadow_maps_rendered");
    csv += map_costs ? ",shadow_maps_rendered,shadow_ms_per_map\n" : "\n";
    for (const nlohmann::json& r : rows) {
        char error_fields[160] = ",,,";
        if (const nlohmann::json& e = r.at("error"); e.is_object())
            std::snprintf(error_fields, sizeof error_fields, "%.6g,%.6g,%.3f,%zu",
                          numberOr(e.at("relative_rmse"), std::nan("")), e.at("max_abs").get<double>(),
                          numberOr(e.at("psnr_db"), HUGE_VAL), e.at("pixels_over_one_step").get<std::size_t>());
        char line[768];
        std::snprintf(line, sizeof line, "%s,%s,%g,%zu,%d,%.3f,%.3f,%.3f,%.3f,%d,%llu,%llu,%.5f,%d,%zu,%s,%s,%s\n",
                      strategyColumn(r).c_str(), r.at("layout").get<std::string>().c_str(),
                      r.at("cutoff").get<double>(), r.at("lights").get<std::size_t>(), r.at("skipped").get<bool>() ? 1 : 0,
                      r.at("median_ms").get<double>(), r.at("min_ms").get<double>(), r.at("max_ms").get<double>(),
                      r.value("readback_ms", 0.0), r.at("noisy").get<bool>() ? 1 : 0, r.at("evaluated_pairs").get<unsigned long long>(),
                      r.at("oracle_pairs").get<unsigned long long>(), r.at("efficiency").get<double>(),
                      r.at("gbuffer_bytes_per_pixel").get<int>(), r.at("gl_target_bytes").get<std::size_t>(),
                      r.at("auto_choice").get<std::string>().c_str(), error_fields, passList(r.at("pass_ms")).c_str());
        csv += line;
        if (shadow_axes) {
            csv.pop_back();  // the line's newline: the shadow columns follow
            std::string extra = "," + std::to_string(r.value("shadow_map", 0)) + "," + r.value("shadow_filter", std::string());
            const nlohmann::json e = r.value("shadow_error", nlohmann::json());
            extra += e.is_object() ? "," + std::to_string(e.at("misclassified_pixels").get<std::size_t>()) + "," +
                                         std::to_string(e.at("misclassified_outside_band").get<std::size_t>())
                                   : ",,";
            csv += extra + "\n";
        }
        if (map_costs) {
            csv.pop_back();
            char extra[64] = ",,";
            if (r.contains("shadow_maps_rendered")) {
                const nlohmann::json& per_map = r.at("shadow_ms_per_map");
                if (per_map.is_number())
                    std::snprintf(extra, sizeof extra, ",%g,%.3f", r.at("shadow_maps_rendered").get<double>(),
                                  per_map.get<double>());
                else
                    std::snprintf(extra, sizeof extra, ",%g,", r.at("shadow_maps_rendered").get<double>());
            }
            csv += std::string(extra) + "\n";
        }
    }
    return csv;
}

Result<void> writeBenchFiles(const std::string& out_dir, const nlohmann::json& doc) {
    if (auto ok = writeFileAtomically(out_dir + "/bench.json", doc.dump(2) + "\n"); !ok) return ok;
    return writeFileAtomically(out_dir + "/bench.csv", benchCsv(doc["rows"]));
}

void plotBench(const std::string& out_dir, const CommonOptions& options) {
    // The plots are drawn by a script with matplotlib (Debian python3-matplotlib); the
    // benchmark's numbers do not depend on it, so a missing plotter is a warning.
    const std::filesystem::path script = std::filesystem::path(GBR_SOURCE_ROOT) / "scripts/plot_bench.py";
    if (!std::filesystem::exists(script)) {
        printWarning(options, "no plots: " + script.string() + " not found");
        return;
    }
    // Debian's interpreter, which has python3-matplotlib: a python3 earlier on PATH (pyenv,
    // a virtual environment) usually lacks it.
    const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string command = python + " '" + script.string() + "' '" + out_dir + "/bench.json' '" + out_dir + "'";
    std::fflush(stdout);  // the table first, then anything the script prints
    if (std::system(command.c_str()) != 0)
        printWarning(options, "no plots: " + command + " failed (is python3-matplotlib installed?)");
    else
        printNote(options, "plots in " + out_dir);
}

}  // namespace gbr::cli
