// gbr bench [SCENE] (SPEC 9): every strategy x light count, steady-state frames of one
// renderer (the scene uploaded once per light count), medians of --frames after --warmup,
// timed with a wall clock around glFinish. A table on stdout, bench.json and bench.csv in
// --out, and the plots drawn by scripts/plot_bench.py when python3-matplotlib is present.
#include "cli/cli_common.h"
#include "cli/subcommands.h"
#include "render/renderer.h"
#include "scene/light_generator.h"
#include "scene/scene_loader.h"
#include "util/atomic_file.h"
#include "util/resources.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include <unistd.h>

namespace gbr::cli {

namespace {

struct Row {
    std::string strategy;
    std::size_t lights = 0;
    bool skipped = false;
    std::string note;
    double median_ms = 0, min_ms = 0, max_ms = 0;
    std::map<std::string, double> pass_ms;  // medians
    std::uint64_t evaluated = 0, oracle = 0;
    int gbuffer_bytes = 0;
    std::size_t target_bytes = 0;
    std::string auto_choice;
};

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

Result<std::vector<std::size_t>> parseCounts(const std::string& text) {
    std::vector<std::size_t> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const unsigned long long n = std::strtoull(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || n == 0 || n > kMaxLights)
            return badInput("--lights: '" + item + "' is not a light count in 1.." + std::to_string(kMaxLights));
        out.push_back(std::size_t(n));
    }
    if (out.empty()) return badInput("--lights: give at least one count");
    return out;
}

Result<std::vector<LightingStrategy>> parseStrategies(const std::string& text) {
    std::vector<LightingStrategy> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto s = strategyFromName(item);
        if (!s || *s == LightingStrategy::Auto)
            return badInput("--strategies: unknown strategy '" + item + "' (forward, deferred-naive, volumes, tiled, clustered)");
        out.push_back(*s);
    }
    if (out.empty()) return badInput("--strategies: give at least one strategy");
    return out;
}

class BenchCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("bench", "the many-lights benchmark: every strategy x light count, steady-state frames");
        command_->add_option("SCENE", scene_path_, "scene file; omitted: the built-in many-lights scene");
        command_->add_option("--lights", lights_, "light counts, comma-separated (the scene's generators are rescaled)")
            ->capture_default_str();
        command_->add_option("--strategies", strategies_, "strategies, comma-separated")->capture_default_str();
        command_->add_option("--frames", frames_, "timed frames per row (median, min, max)")->capture_default_str()
            ->check(CLI::Range(1, 1000));
        command_->add_option("--warmup", warmup_, "untimed frames before each row (shader JIT, caches)")
            ->capture_default_str()->check(CLI::Range(0, 1000));
        command_->add_option("--out", out_dir_, "folder for bench.json, bench.csv and the plots")->capture_default_str();
        command_->add_option("--budget-s", budget_s_, "skip rows whose estimated time exceeds this many seconds")
            ->capture_default_str();
        addCommonOptions(*command_, options_, true, false);
        options_.size = "1280x720";
    }

    Result<void> execute() override {
        auto counts = parseCounts(lights_);
        if (!counts) return std::unexpected(counts.error());
        const bool own_lights = !scene_path_.empty() && command_->count("--lights") == 0;
        auto strategies = parseStrategies(strategies_);
        if (!strategies) return std::unexpected(strategies.error());
        std::error_code ec;
        std::filesystem::create_directories(out_dir_, ec);
        if (ec) return runtimeError("--out " + out_dir_ + ": cannot create the folder: " + ec.message());
        if (auto ok = checkOutputs({{"--out", out_dir_ + "/bench.json"}, {"--out", out_dir_ + "/bench.csv"}}); !ok)
            return ok;

        auto base = loadBenchScene();
        if (!base) return std::unexpected(base.error());
        auto render_options = renderOptionsFrom(options_);
        if (!render_options) return std::unexpected(render_options.error());
        auto context = openContext(options_);
        if (!context) return std::unexpected(context.error());
        Renderer renderer;
        std::vector<Row> rows;
        const bool tty = !options_.quiet && ::isatty(2);
        const std::size_t total_rows = counts->size() * strategies->size();
        std::map<std::string, std::pair<std::size_t, double>> last;  // strategy -> (lights, ms)
        const auto start = std::chrono::steady_clock::now();
        // A scene given on the command line keeps its own lights unless --lights rescales them.
        if (own_lights) *counts = {base->lights.size()};
        for (std::size_t n : *counts) {
            Scene scene = *base;
            if (!own_lights)
                if (auto ok = rescaleGenerators(scene, n); !ok) return ok;
            if (auto ok = renderer.setScene(scene); !ok) return ok;
            // The oracle (pairs whose contribution reaches the cutoff) is the same for every
            // strategy: counted once per light count, on the clustered lists.
            RenderOptions oracle_options = *render_options;
            oracle_options.strategy = LightingStrategy::Clustered;
            oracle_options.oracle = true;
            oracle_options.png_output = false;
            auto oracle_frame = renderer.renderFrame(frameInputOf(scene), oracle_options);
            if (!oracle_frame) return std::unexpected(oracle_frame.error());
            RenderOptions auto_options = *render_options;
            auto_options.strategy = LightingStrategy::Auto;
            auto auto_plan = Renderer::plan(scene, auto_options);
            const std::string auto_choice = auto_plan ? strategyName(auto_plan->strategy) : "?";
            for (LightingStrategy strategy : *strategies) {
                Row row{.strategy = strategyName(strategy), .lights = scene.lights.size(), .auto_choice = auto_choice};
                row.oracle = oracle_frame->oracle_pairs;
                // Estimate from this strategy's previous row, scaled by the light count
                // (the naive strategies are linear in it; the culled ones grow more slowly).
                if (auto it = last.find(row.strategy); it != last.end() && budget_s_ > 0) {
                    const double per_frame = it->second.second * double(n) / double(std::max<std::size_t>(it->second.first, 1));
                    const double estimate_s = per_frame * (frames_ + warmup_) / 1000.0;
                    if (estimate_s > budget_s_) {
                        row.skipped = true;
                        char note[160];
                        std::snprintf(note, sizeof note, "skipped: estimated %.0f s > --budget-s %.0f", estimate_s, budget_s_);
                        row.note = note;
                        rows.push_back(row);
                        continue;
                    }
                }
                RenderOptions o = *render_options;
                o.strategy = strategy;
                o.png_output = false;
                std::vector<double> frame_ms;
                std::map<std::string, std::vector<double>> pass_ms;
                for (int k = 0; k < warmup_ + frames_; ++k) {
                    auto frame = renderer.renderFrame(frameInputOf(scene), o);
                    if (!frame) return std::unexpected(frame.error());
                    if (k < warmup_) continue;
                    frame_ms.push_back(frame->total_ms);
                    for (const PassTiming& t : frame->timings) pass_ms[t.pass].push_back(t.ms);
                    row.evaluated = frame->pixel_light_pairs;
                    row.gbuffer_bytes = frame->plan.gbuffer_bytes_per_pixel;
                    row.target_bytes = frame->target_bytes;
                }
                row.median_ms = median(frame_ms);
                row.min_ms = *std::min_element(frame_ms.begin(), frame_ms.end());
                row.max_ms = *std::max_element(frame_ms.begin(), frame_ms.end());
                for (const auto& [pass, v] : pass_ms) row.pass_ms[pass] = median(v);
                last[row.strategy] = {n, row.median_ms};
                rows.push_back(row);
                if (tty) {
                    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                    const double left = elapsed / double(rows.size()) * double(total_rows - rows.size());
                    std::fprintf(stderr, "\rgbr bench: row %zu/%zu (%s, %zu lights), about %.0f s left   ",
                                 rows.size(), total_rows, row.strategy.c_str(), row.lights, left);
                }
            }
        }
        if (tty) std::fputc('\n', stderr);
        printTable(rows);
        if (auto ok = writeOutputs(rows, (*context)->backendName()); !ok) return ok;
        plot();
        return {};
    }

private:
    Result<Scene> loadBenchScene() {
        if (!scene_path_.empty()) return loadSceneForCommand(scene_path_, options_);
        const auto text = findResource("scenes/many-lights.json");
        if (!text) return runtimeError("internal: the built-in many-lights scene is not embedded");
        auto scene = parseSceneJson(*text, "(built-in many-lights scene)", std::filesystem::current_path(),
                                    LoadOptions{options_.allow_energy_gain});
        if (!scene) return scene;
        // --size (default 1280x720) applies as for a file.
        if (!options_.size.empty()) {
            int w = 0, h = 0;
            if (std::sscanf(options_.size.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > kMaxImageSide ||
                h > kMaxImageSide)
                return badInput("--size: expected WxH with sides in 1.." + std::to_string(kMaxImageSide));
            scene->image.width = w;
            scene->image.height = h;
        }
        return scene;
    }

    static void printTable(const std::vector<Row>& rows) {
        std::printf("%-15s %8s %10s %10s %10s %14s %14s %6s  %s\n", "strategy", "lights", "median_ms", "min_ms",
                    "max_ms", "evaluated", "oracle", "eff", "passes (median ms)");
        for (const Row& r : rows) {
            if (r.skipped) {
                std::printf("%-15s %8zu  %s\n", r.strategy.c_str(), r.lights, r.note.c_str());
                continue;
            }
            std::string passes;
            for (const auto& [p, ms] : r.pass_ms) {
                char item[64];
                std::snprintf(item, sizeof item, "%s %.1f ", p.c_str(), ms);
                passes += item;
            }
            std::printf("%-15s %8zu %10.1f %10.1f %10.1f %14llu %14llu %6.3f  %s\n", r.strategy.c_str(), r.lights,
                        r.median_ms, r.min_ms, r.max_ms, (unsigned long long)r.evaluated,
                        (unsigned long long)r.oracle, r.evaluated ? double(r.oracle) / double(r.evaluated) : 0.0,
                        passes.c_str());
        }
    }

    Result<void> writeOutputs(const std::vector<Row>& rows, const std::string& backend) {
        nlohmann::json json_rows = nlohmann::json::array();
        std::string csv = "strategy,lights,skipped,median_ms,min_ms,max_ms,evaluated_pairs,oracle_pairs,efficiency,"
                          "gbuffer_bytes_per_pixel,target_bytes,auto_choice,passes\n";
        for (const Row& r : rows) {
            const double eff = r.evaluated ? double(r.oracle) / double(r.evaluated) : 0.0;
            json_rows.push_back({{"strategy", r.strategy}, {"lights", r.lights}, {"skipped", r.skipped},
                                 {"note", r.note}, {"median_ms", r.median_ms}, {"min_ms", r.min_ms},
                                 {"max_ms", r.max_ms}, {"pass_ms", r.pass_ms}, {"evaluated_pairs", r.evaluated},
                                 {"oracle_pairs", r.oracle}, {"efficiency", eff},
                                 {"gbuffer_bytes_per_pixel", r.gbuffer_bytes}, {"gl_target_bytes", r.target_bytes},
                                 {"auto_choice", r.auto_choice}});
            std::string passes;
            for (const auto& [p, ms] : r.pass_ms) passes += (passes.empty() ? "" : ";") + p + "=" + std::to_string(ms);
            char line[512];
            std::snprintf(line, sizeof line, "%s,%zu,%d,%.3f,%.3f,%.3f,%llu,%llu,%.5f,%d,%zu,%s,%s\n", r.strategy.c_str(),
                          r.lights, r.skipped ? 1 : 0, r.median_ms, r.min_ms, r.max_ms, (unsigned long long)r.evaluated,
                          (unsigned long long)r.oracle, eff, r.gbuffer_bytes, r.target_bytes, r.auto_choice.c_str(),
                          passes.c_str());
            csv += line;
        }
        const nlohmann::json doc = {{"backend", backend}, {"size", options_.size}, {"frames", frames_},
                                    {"warmup", warmup_}, {"cutoff", options_.cutoff}, {"rows", json_rows}};
        if (auto ok = writeFileAtomically(out_dir_ + "/bench.json", doc.dump(2) + "\n"); !ok) return ok;
        return writeFileAtomically(out_dir_ + "/bench.csv", csv);
    }

    void plot() {
        // The plots are drawn by a script with matplotlib (Debian python3-matplotlib); the
        // benchmark's numbers do not depend on it, so a missing plotter is a warning.
        const std::filesystem::path script = std::filesystem::path(GBR_SOURCE_ROOT) / "scripts/plot_bench.py";
        if (!std::filesystem::exists(script)) {
            printWarning(options_, "no plots: " + script.string() + " not found");
            return;
        }
        const std::string command = "python3 '" + script.string() + "' '" + out_dir_ + "/bench.json' '" + out_dir_ + "'";
        if (std::system(command.c_str()) != 0)
            printWarning(options_, "no plots: " + command + " failed (is python3-matplotlib installed?)");
        else
            printNote(options_, "plots in " + out_dir_);
    }

    std::string scene_path_;
    std::string lights_ = "1,16,256,1024,4096,16384,65536";
    std::string strategies_ = "forward,deferred-naive,volumes,tiled,clustered";
    int frames_ = 5;
    int warmup_ = 2;
    std::string out_dir_ = "bench";
    double budget_s_ = 120.0;
    CommonOptions options_;
};

}  // namespace

std::unique_ptr<Subcommand> makeBenchCommand() { return std::make_unique<BenchCommand>(); }

}  // namespace gbr::cli
