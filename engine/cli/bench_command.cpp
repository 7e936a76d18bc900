// gbr bench [SCENE] (SPEC 9): every strategy x light count, steady-state frames of one
// renderer (the scene uploaded once per light count), medians of --frames after --warmup,
// timed with a wall clock around glFinish. With --error each row is also rendered at a
// reduced size (--error-size) and measured against the exact CPU reference (SPEC 8, cutoff
// 0) at that size, traced once per light count; --sweep adds the G-buffer layout and the
// cutoff EPS as axes (time against error). A table on stdout, bench.json and bench.csv in
// --out, and the plots drawn by scripts/plot_bench.py when python3-matplotlib is present.
#include "cli/bench_merge.h"
#include "cli/bench_output.h"
#include "cli/cli_common.h"
#include "cli/subcommands.h"
#include "image/channel_names.h"
#include "image/metrics.h"
#include "reference/reference_renderer.h"
#include "render/frame_image.h"
#include "render/renderer.h"
#include "scene/camera_choice.h"
#include "scene/light_generator.h"
#include "scene/scene_loader.h"
#include "util/file_read.h"
#include "util/resources.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <expected>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include <unistd.h>

namespace gbr::cli {

namespace {

// One point of the sweep: what a row renders with.
struct Config {
    LightingStrategy strategy = LightingStrategy::DeferredNaive;
    // tiled: where its lights are culled; named (tiled/cpu, tiled/gpu in --strategies) or Auto.
    LightCulling culling = LightCulling::Auto;
    GBufferLayoutKind layout = GBufferLayoutKind::Full;
    double cutoff = 1e-3;
    // --sweep over a scene with shadow-casting lights: every casting light's map size and
    // filter (0: the scene's own, no shadow axes).
    int shadow_map = 0;
    ShadowFilter shadow_filter = ShadowFilter::Hard;
    std::string label() const {
        char eps[32];
        std::snprintf(eps, sizeof eps, "%g", cutoff);
        std::string out = std::string(strategyName(strategy)) +
                          (culling == LightCulling::Auto ? "" : std::string("/") + cullingName(culling)) + "/" +
                          gbufferLayoutName(layout) + "/" + eps;
        if (shadow_map > 0)
            out += "/" + std::to_string(shadow_map) + (shadow_filter == ShadowFilter::Pcf ? "-pcf" : "-hard");
        return out;
    }
};

// The pass whose time is the readback column: with no window, the present pass reads the
// tonemapped 8-bit image back (passes/present_pass.h).
constexpr std::string_view kReadbackPass = "present";

struct Row {
    std::size_t index = 0;  // in the whole row set: light count after light count, config after config
    std::string strategy;
    std::string culling;      // tiled: where its lights were culled (cpu, gpu); empty otherwise
    bool culling_axis = false;  // named in --strategies (tiled/cpu, tiled/gpu): part of the row's name
    std::string layout;
    double cutoff = 0.0;
    std::string label;
    std::size_t lights = 0;
    bool skipped = false;
    std::string note;
    double median_ms = 0, min_ms = 0, max_ms = 0;  // frames to the tonemapped image in GL memory
    double readback_ms = 0;                  // median: that image read back to the CPU (SPEC 9)
    std::map<std::string, double> pass_ms;  // medians, the readback apart
    std::uint64_t evaluated = 0, oracle = 0;
    int gbuffer_bytes = 0;
    std::size_t target_bytes = 0;
    std::string auto_choice;  // what auto picks at this light count; for an auto row, what it chose
    int shadow_map = 0;       // the sweep's shadow axes (0: none)
    std::string shadow_filter;
    // --shadowed-spots: the casting lights' maps re-rendered per timed frame (median), and the
    // shadow-map pass's ms per map re-rendered (median over the frames that drew one).
    std::optional<double> shadow_maps_rendered, shadow_ms_per_map;
    std::optional<ImageMetrics> error;  // with --error: against the exact reference
    std::string error_note;             // why there is no error measurement
    double spread() const { return min_ms > 0 ? max_ms / min_ms : 0.0; }
    // SPEC 9: a row whose slowest timed frame took more than 1.5 times its fastest.
    bool noisy() const { return !skipped && spread() > kNoisySpread; }
    static constexpr double kNoisySpread = 1.5;
};

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

template <typename T>
using ItemOr = std::expected<T, std::string>;  // an item's value, or what is wrong with it

// A comma-separated list given to `option`: each item through `parse_item`, which returns its
// value or what is wrong with it; at least one item (`what` names one in the message).
template <typename T, typename ParseItem>
Result<std::vector<T>> parseList(const std::string& text, const std::string& option, const std::string& what,
                                 ParseItem parse_item) {
    std::vector<T> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        auto value = parse_item(item);
        if (!value) return badInput(option + ": " + value.error());
        out.push_back(std::move(*value));
    }
    if (out.empty()) return badInput(option + ": give at least one " + what);
    return out;
}

Result<std::vector<std::size_t>> parseCounts(const std::string& text) {
    const auto parse = [](const std::string& item) -> ItemOr<std::size_t> {
        char* end = nullptr;
        const unsigned long long n = std::strtoull(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || n == 0 || n > kMaxLights)
            return std::unexpected("'" + item + "' is not a light count in 1.." + std::to_string(kMaxLights));
        return std::size_t(n);
    };
    return parseList<std::size_t>(text, "--lights", "count", parse);
}

// A strategy of --strategies, with tiled's culling where the item names it (tiled/cpu, tiled/gpu).
struct StrategyItem {
    LightingStrategy strategy = LightingStrategy::DeferredNaive;
    LightCulling culling = LightCulling::Auto;
};

Result<std::vector<StrategyItem>> parseStrategies(const std::string& text) {
    const auto parse = [](const std::string& item) -> ItemOr<StrategyItem> {
        // auto: each row renders with what the renderer picks at its light count (as --lighting
        // auto does), and says what that was.
        // tiled/cpu, tiled/gpu: tiled with its lights culled there (--culling).
        if (const std::size_t slash = item.find('/'); slash != std::string::npos) {
            const auto culling = cullingFromName(item.substr(slash + 1));
            if (item.substr(0, slash) != "tiled" || !culling || *culling == LightCulling::Auto)
                return std::unexpected("unknown strategy '" + item +
                                       "' (only tiled names a culling: tiled/cpu or tiled/gpu)");
            return StrategyItem{LightingStrategy::Tiled, *culling};
        }
        const auto s = strategyFromName(item);
        if (!s)
            return std::unexpected("unknown strategy '" + item + "' (auto, forward, deferred-naive, volumes, " +
                                   "tiled, tiled/cpu, tiled/gpu, clustered)");
        return StrategyItem{*s, LightCulling::Auto};
    };
    return parseList<StrategyItem>(text, "--strategies", "strategy", parse);
}

Result<std::vector<double>> parseCutoffs(const std::string& text) {
    const auto parse = [](const std::string& item) -> ItemOr<double> {
        char* end = nullptr;
        const double eps = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !(eps >= 0.0) || eps >= 1.0)
            return std::unexpected("'" + item + "' is not a cutoff EPS in [0, 1)");
        return eps;
    };
    return parseList<double>(text, "--cutoffs", "EPS", parse);
}

Result<std::vector<GBufferLayoutKind>> parseLayouts(const std::string& text) {
    const auto parse = [](const std::string& item) -> ItemOr<GBufferLayoutKind> {
        if (item == "full") return GBufferLayoutKind::Full;
        if (item == "compact") return GBufferLayoutKind::Compact;
        return std::unexpected("unknown G-buffer layout '" + item + "' (full, compact)");
    };
    return parseList<GBufferLayoutKind>(text, "--layouts", "layout", parse);
}

Result<std::vector<int>> parseShadowSizes(const std::string& text) {
    const auto parse = [](const std::string& item) -> ItemOr<int> {
        char* end = nullptr;
        const long n = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || n < kMinShadowMapSize || n > kMaxShadowMapSize || (n & (n - 1)) != 0)
            return std::unexpected("'" + item + "' is not a power of two in " + std::to_string(kMinShadowMapSize) +
                                   ".." + std::to_string(kMaxShadowMapSize));
        return int(n);
    };
    return parseList<int>(text, "--shadow-sizes", "map size", parse);
}

Result<std::vector<ShadowFilter>> parseShadowFilters(const std::string& text) {
    const auto parse = [](const std::string& item) -> ItemOr<ShadowFilter> {
        if (item == "hard") return ShadowFilter::Hard;
        if (item == "pcf") return ShadowFilter::Pcf;
        return std::unexpected("unknown filter '" + item + "' (hard, pcf)");
    };
    return parseList<ShadowFilter>(text, "--shadow-filters", "filter", parse);
}

// Whether any light of the scene, or any light a generator makes, casts a shadow.
bool castsShadows(const Scene& scene) {
    for (const Light& l : scene.lights)
        if (l.shadow.casts) return true;
    for (const auto& g : scene.generators)
        if (g.prototype.shadow.casts) return true;
    return false;
}

// The scene's lights with every casting light's map size and filter set to the row's.
std::vector<Light> lightsOf(const Scene& scene, const Config& config) {
    std::vector<Light> lights = scene.lights;
    if (config.shadow_map > 0)
        for (Light& l : lights)
            if (l.shadow.casts) {
                l.shadow.map_size = config.shadow_map;
                l.shadow.filter = config.shadow_filter;
            }
    return lights;
}

// --shadowed-spots N: the first N spots of the light list cast (the defaults: 2048, hard), and
// a directional light is added that casts too; with `casts` false (--shadows off) the same
// lights are added and move, casting nothing, which is the unshadowed frame to compare with.
// Returns the indices of the lights that move from frame to frame (movingLights).
std::vector<std::size_t> addShadowedSpots(Scene& scene, int count, bool casts) {
    std::vector<std::size_t> moving;
    if (count <= 0) return moving;
    for (std::size_t i = 0; i < scene.lights.size() && int(moving.size()) < count; ++i) {
        Light& l = scene.lights[i];
        if (l.type != LightType::Spot) continue;
        l.shadow = LightShadow{};
        l.shadow.casts = casts;
        moving.push_back(i);
    }
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(-0.35, -1.0, -0.25));
    sun.intensity = glm::dvec3(0.25, 0.24, 0.22);
    sun.shadow.casts = casts;
    scene.lights.push_back(sun);
    moving.push_back(scene.lights.size() - 1);
    return moving;
}

// The lights of timed frame `k` (warm-up frames counted): the moving ones shifted so that no
// two consecutive frames see one in the same place, and every casting light's map is drawn
// again. Spots circle their place (0.25 m, 12 frames a turn, each its own phase); the
// directional light turns about the vertical by 1 degree a frame.
std::vector<Light> movingLights(std::vector<Light> lights, const std::vector<std::size_t>& moving, int k) {
    constexpr double kTwoPi = 6.283185307179586;
    for (std::size_t m = 0; m < moving.size(); ++m) {
        Light& l = lights[moving[m]];
        if (l.type == LightType::Directional) {
            const double a = glm::radians(double(k + 1));
            const glm::dvec3 d = l.direction;
            l.direction = glm::normalize(glm::dvec3(d.x * std::cos(a) - d.z * std::sin(a), d.y,
                                                    d.x * std::sin(a) + d.z * std::cos(a)));
        } else {
            const double a = kTwoPi * (double(k + 1) / 12.0 + double(m) / double(moving.size()));
            l.position += 0.25 * glm::dvec3(std::cos(a), 0.0, std::sin(a));
        }
    }
    return lights;
}

// What a run measures, from the command's options.
struct BenchPlan {
    std::vector<std::size_t> counts;  // light counts
    bool own_lights = false;          // a scene given on the command line without --lights
    std::vector<StrategyItem> strategies;
    std::vector<double> cutoffs;
    std::vector<Config> configs;  // layout x cutoff x strategy
    bool error = false;           // measure each row against the reference at error_w x error_h
    bool shadows = false;         // the scene casts shadows: the reference traces shadowed too
    int shadowed_spots = 0;       // --shadowed-spots: casting spots (and a directional light) that move
    bool shadowed_spots_cast = true;  // false with --shadows off: the same lights, casting nothing
    int error_w = 0, error_h = 0;
    int frames = 0, warmup = 0;
    double budget_s = 0.0;
    bool tty = false;  // progress on stderr
    // --shard K/N: rows whose index i has i % N == K - 1 (K is 1-based: the K-th of N).
    struct Shard {
        std::size_t index = 1, count = 1;
        bool has(std::size_t row) const { return row % count == index - 1; }
    } shard;
    std::size_t rowsInShard() const {
        std::size_t n = 0;
        for (std::size_t i = 0; i < counts.size() * configs.size(); ++i) n += shard.has(i);
        return n;
    }
};

// --shard K/N: whole numbers, 1 <= K <= N.
Result<BenchPlan::Shard> parseShard(const std::string& text) {
    unsigned long k = 0, n = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lu/%lu%c", &k, &n, &tail) != 2 || text.find_first_of("+- ") != std::string::npos ||
        n < 1 || n > 1000000 || k < 1 || k > n)
        return badInput("--shard " + text + ": expected K/N with 1 <= K <= N <= 1000000 (the K-th of N shards, "
                        "counted from 1)");
    return BenchPlan::Shard{k, n};
}

// FNV-1a, 64 bits: a scene file's identity in a sweep (two shards must render the same bytes).
std::string fnv1a64(std::string_view bytes) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", (unsigned long long)h);
    return text;
}

// The rows of one run, light count after light count, and what --budget-s's estimates learn
// from the rows before.
class BenchRun {
public:
    BenchRun(Renderer& renderer, const BenchPlan& plan, const RenderOptions& options)
        : renderer_(renderer), plan_(plan), options_(options), start_(std::chrono::steady_clock::now()) {}

    // Every configuration at `n` lights (the count_index-th light count) that belongs to the
    // shard: `base` with its generators rescaled to n, or as it is when it keeps its own lights.
    // A light count none of whose rows is in the shard costs nothing.
    Result<void> measureLightCount(const Scene& base, std::size_t n, std::size_t count_index) {
        const std::size_t first_row = count_index * plan_.configs.size();
        bool any = false;
        for (std::size_t c = 0; c < plan_.configs.size(); ++c) any = any || plan_.shard.has(first_row + c);
        if (!any) return {};
        Scene scene = base;
        if (!plan_.own_lights)
            if (auto ok = rescaleGenerators(scene, n); !ok) return ok;
        moving_ = addShadowedSpots(scene, plan_.shadowed_spots, plan_.shadowed_spots_cast);
        if (auto ok = renderer_.setScene(scene); !ok) return ok;
        auto oracle_pairs = countOraclePairs(scene);
        if (!oracle_pairs) return std::unexpected(oracle_pairs.error());
        Scene small = scene;
        small.image.width = plan_.error_w;
        small.image.height = plan_.error_h;
        reference_.reset();
        raster_ids_.reset();
        reference_note_.clear();
        if (plan_.error)
            if (auto ok = traceReference(small, n); !ok) return ok;
        RenderOptions auto_options = options_;
        auto_options.strategy = LightingStrategy::Auto;
        auto auto_plan = Renderer::plan(scene, auto_options);
        const std::string auto_choice = auto_plan ? strategyName(auto_plan->strategy) : "?";
        for (std::size_t c = 0; c < plan_.configs.size(); ++c) {
            if (!plan_.shard.has(first_row + c)) continue;
            const Config& config = plan_.configs[c];
            Row row{.index = first_row + c,
                    .strategy = strategyName(config.strategy),
                    .culling_axis = config.culling != LightCulling::Auto,
                    .layout = gbufferLayoutName(config.layout),
                    .cutoff = config.cutoff,
                    .label = config.label(),
                    .lights = scene.lights.size(),
                    .auto_choice = auto_choice};
            row.oracle = (*oracle_pairs)[config.cutoff];
            if (auto note = budgetSkipNote(row.label, n)) {
                row.skipped = true;
                row.note = *note;
                rows_.push_back(row);
                continue;
            }
            RenderOptions o = options_;
            o.strategy = config.strategy;
            if (config.culling != LightCulling::Auto) o.culling = config.culling;
            o.gbuffer = config.layout;
            o.cutoff = config.cutoff;
            row.shadow_map = config.shadow_map;
            if (config.shadow_map > 0) row.shadow_filter = config.shadow_filter == ShadowFilter::Pcf ? "pcf" : "hard";
            const std::vector<Light> lights = lightsOf(scene, config);
            if (auto ok = timeFrames(scene, lights, o, n, row); !ok) return ok;
            if (row.skipped) {
                rows_.push_back(row);
                continue;
            }
            if (reference_) {
                if (auto ok = measureError(small, lights, o, row); !ok) return ok;
            } else if (plan_.error) {
                row.error_note = reference_note_;
            }
            rows_.push_back(row);
            reportProgress(row);
        }
        return {};
    }

    const std::vector<Row>& rows() const { return rows_; }

private:
    // The oracle (pairs whose contribution reaches the cutoff) is the same for every strategy
    // and layout: counted once per light count and cutoff, on the clustered lists.
    Result<std::map<double, std::uint64_t>> countOraclePairs(const Scene& scene) {
        std::map<double, std::uint64_t> out;
        for (double cutoff : plan_.cutoffs) {
            RenderOptions o = options_;
            o.strategy = LightingStrategy::Clustered;
            o.gbuffer = GBufferLayoutKind::Full;
            o.cutoff = cutoff;
            o.oracle = true;
            auto frame = renderer_.renderFrame(frameInputOf(scene), o);
            if (!frame) return std::unexpected(frame.error());
            out[cutoff] = frame->oracle_pairs;
        }
        return out;
    }

    // The exact reference at the reduced size, traced once per light count unless the time
    // the last one took, scaled by the light count, exceeds --budget-s.
    Result<void> traceReference(const Scene& small, std::size_t n) {
        const double estimate_s = last_reference_ ? last_reference_->second * double(n) /
                                                        double(std::max<std::size_t>(last_reference_->first, 1))
                                                  : 0.0;
        if (plan_.budget_s > 0 && estimate_s > plan_.budget_s) {
            char note[160];
            std::snprintf(note, sizeof note, "no error: the reference would take about %.0f s > --budget-s %.0f",
                          estimate_s, plan_.budget_s);
            reference_note_ = note;
            return {};
        }
        const auto t0 = std::chrono::steady_clock::now();
        auto image = renderReference(
            small, {.cutoff = 0.0, .progress = false, .terms = false, .ids = true, .shadowed = plan_.shadows});
        if (!image) return std::unexpected(image.error());
        reference_ = std::move(*image);
        last_reference_ = {n, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
        return {};
    }

    // --budget-s before a row, from the rows of this configuration measured so far (at other
    // light counts), never from a cost assumed linear in the light count: the culled strategies
    // grow far slower (a fixed part, geometry and the per-pixel work, dominates at few lights).
    // Skipped unrun when that is certain (a row at fewer lights already took this long per
    // frame: more lights never cost less), or when two measured rows, extrapolated as a power
    // of the light count fitted through them (exponent in [0, 1]), say so. With one measured
    // row there is no slope to go by: the row runs and timeFrames() decides on its first frame,
    // unless even one frame could take ten budgets (that row's time scaled linearly, the most
    // a frame can grow), which guards against a frame that would hang the run.
    std::optional<std::string> budgetSkipNote(const std::string& label, std::size_t n) const {
        const auto it = measured_.find(label);
        if (it == measured_.end() || plan_.budget_s <= 0) return std::nullopt;
        const std::map<std::size_t, double>& rows = it->second;
        const int frames = plan_.frames + plan_.warmup;
        char note[240];
        double at_least_ms = 0.0;
        std::size_t lower_from = 0;
        for (const auto& [lights, ms] : rows)
            if (lights <= n && ms > at_least_ms) at_least_ms = ms, lower_from = lights;
        if (at_least_ms * frames / 1000.0 > plan_.budget_s) {
            std::snprintf(note, sizeof note,
                          "skipped: estimated at least %.3g s (%d frames, each at least the %zu-light row's %.3g ms) "
                          "> --budget-s %g",
                          at_least_ms * frames / 1000.0, frames, lower_from, at_least_ms, plan_.budget_s);
            return note;
        }
        // The measured counts nearest to n (in ratio), nearest first.
        std::vector<std::pair<std::size_t, double>> nearest(rows.begin(), rows.end());
        const auto distance = [n](std::size_t lights) {
            return std::abs(std::log(double(std::max<std::size_t>(lights, 1)) / double(n)));
        };
        std::sort(nearest.begin(), nearest.end(),
                  [&](const auto& a, const auto& b) { return distance(a.first) < distance(b.first); });
        const auto [m1, t1] = nearest[0];
        if (nearest.size() >= 2) {
            const auto [m2, t2] = nearest[1];
            const double k = std::clamp(std::log(t1 / t2) / std::log(double(m1) / double(m2)), 0.0, 1.0);
            const double per_frame_ms = t1 * std::pow(double(n) / double(m1), k);
            const double estimate_s = per_frame_ms * frames / 1000.0;
            if (estimate_s <= plan_.budget_s) return std::nullopt;
            std::snprintf(note, sizeof note,
                          "skipped: estimated %.3g s (%d frames of %.3g ms: the %zu-light row's %.3g ms x "
                          "(lights ratio)^%.2f, the slope from the %zu-light row) > --budget-s %g",
                          estimate_s, frames, per_frame_ms, m1, t1, k, m2, plan_.budget_s);
            return note;
        }
        const double up_to_s = t1 * std::max(1.0, double(n) / double(std::max<std::size_t>(m1, 1))) / 1000.0;
        if (up_to_s <= kHangGuard * plan_.budget_s) return std::nullopt;
        std::snprintf(note, sizeof note,
                      "skipped: one frame could take up to %.3g s (the %zu-light row's %.3g ms, scaled by the light "
                      "count), over %g x --budget-s %g",
                      up_to_s, m1, t1, kHangGuard, plan_.budget_s);
        return note;
    }
    static constexpr double kHangGuard = 10.0;

    // --warmup untimed frames, then --frames timed ones: their median, min and max, each
    // pass's median, and the counts of the last frame. The first frame measures the row for
    // --budget-s: when it, times the frames the row needs, exceeds the budget, the row stops
    // there, skipped with that measurement as its note.
    Result<void> timeFrames(const Scene& scene, const std::vector<Light>& lights, const RenderOptions& o,
                            std::size_t n, Row& row) {
        std::vector<double> frame_ms, readback_ms;
        std::map<std::string, std::vector<double>> pass_ms;
        const int frames = plan_.warmup + plan_.frames;
        // SPEC 9: a frame ends with the tonemapped image in GL memory, as a viewer frame does
        // (the tonemap pass into the 8-bit display target); the present pass, with no window,
        // reads those 8-bit pixels back (a quarter of the float radiance's bytes), and is
        // timed as the readback column, not as part of the frame.
        RenderOptions timed = o;
        timed.display = DisplayOutput{.view = DisplayView::Final, .to_window = false, .capture = true};
        std::vector<double> maps_rendered, ms_per_map;
        std::vector<Light> moved;
        for (int k = 0; k < frames; ++k) {
            FrameInput input = frameInputOf(scene);
            // FrameInput holds a view of the lights: the moved ones must outlive the frame.
            if (!moving_.empty()) moved = movingLights(lights, moving_, frame_counter_++);
            input.lights = moving_.empty() ? std::span<const Light>(lights) : std::span<const Light>(moved);
            auto frame = renderer_.renderFrame(input, timed);
            if (!frame) return std::unexpected(frame.error());
            if (o.strategy == LightingStrategy::Auto) row.auto_choice = strategyName(frame->plan.strategy);
            if (k == 0) {
                measured_[row.label][n] = frame->total_ms;
                const double estimate_s = frame->total_ms * frames / 1000.0;
                if (plan_.budget_s > 0 && frames > 1 && estimate_s > plan_.budget_s) {
                    char note[200];
                    std::snprintf(note, sizeof note,
                                  "skipped after its first frame: %.3g ms, so %d frames would take about %.3g s "
                                  "> --budget-s %g",
                                  frame->total_ms, frames, estimate_s, plan_.budget_s);
                    row.skipped = true;
                    row.note = note;
                    return {};
                }
            }
            if (k < plan_.warmup) continue;
            double readback = 0.0;
            for (const PassTiming& t : frame->timings) {
                if (t.pass == kReadbackPass) readback += t.ms;
                else pass_ms[t.pass].push_back(t.ms);
            }
            frame_ms.push_back(frame->total_ms - readback);
            readback_ms.push_back(readback);
            if (!moving_.empty()) {
                const std::size_t drawn = frame->shadows.maps_rendered;
                maps_rendered.push_back(double(drawn));
                for (const PassTiming& t : frame->timings)
                    if (t.pass == "shadow-maps" && drawn > 0) ms_per_map.push_back(t.ms / double(drawn));
            }
            row.evaluated = frame->pixel_light_pairs;
            if (frame->plan.strategy == LightingStrategy::Tiled) row.culling = cullingName(frame->culling.culling);
            row.gbuffer_bytes = frame->plan.gbuffer_bytes_per_pixel;
            row.target_bytes = frame->target_bytes;
        }
        row.median_ms = median(frame_ms);
        row.min_ms = *std::min_element(frame_ms.begin(), frame_ms.end());
        row.max_ms = *std::max_element(frame_ms.begin(), frame_ms.end());
        row.readback_ms = median(readback_ms);
        for (const auto& [pass, v] : pass_ms) row.pass_ms[pass] = median(v);
        if (!moving_.empty()) {
            row.shadow_maps_rendered = median(maps_rendered);
            if (!ms_per_map.empty()) row.shadow_ms_per_map = median(ms_per_map);
        }
        measured_[row.label][n] = row.median_ms;
        return {};
    }

    // The row's configuration at the reduced size against the exact reference.
    Result<void> measureError(const Scene& small, const std::vector<Light>& lights, const RenderOptions& o,
                              Row& row) {
        RenderOptions e = o;
        e.write_ids = true;  // coverage differences are excluded, as in gbr diff
        e.dump = plan_.shadows;  // the dump's light-count layer carries GL's shadowed count
        FrameInput input = frameInputOf(small);
        input.lights = lights;
        auto frame = renderer_.renderFrame(input, e);
        if (!frame) return std::unexpected(frame.error());
        // Forward writes no ids; both rasterise the same triangles, so the G-buffer's ids
        // stand for it (as in tests/gl/test_accuracy.cpp) and coverage differences at edges
        // are excluded for every strategy alike.
        if (frame->object_ids.empty()) {
            if (!raster_ids_) {
                RenderOptions ids = e;
                ids.strategy = LightingStrategy::DeferredNaive;
                auto ids_frame = renderer_.renderFrame(input, ids);
                if (!ids_frame) return std::unexpected(ids_frame.error());
                raster_ids_ = std::move(*ids_frame);
            }
            frame->object_ids = raster_ids_->object_ids;
            frame->primitive_ids = raster_ids_->primitive_ids;
        }
        MetricsOptions m{.tonemap = {small.image.tonemap, small.image.exposure}, .label_a = row.label,
                         .label_b = "reference"};
        ChannelImage channels = frameChannels(*frame);
        if (plan_.shadows && frame->dump) {
            // shadowed.X as gbr dump writes it: y of the light-count layer, rows top-down.
            ImageChannel shadowed{kShadowedChannel, {}};
            shadowed.values.reserve(frame->dump->light_count.size() / 4);
            for (std::size_t i = 1; i < frame->dump->light_count.size(); i += 4)
                shadowed.values.push_back(frame->dump->light_count[i]);
            channels.channels.push_back(std::move(shadowed));
        }
        auto metrics = compareImages(channels, *reference_, m);
        if (!metrics) return std::unexpected(metrics.error());
        row.error = *metrics;
        return {};
    }

    void reportProgress(const Row& row) const {
        if (!plan_.tty) return;
        const std::size_t total_rows = plan_.rowsInShard();
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double left = elapsed / double(rows_.size()) * double(total_rows - rows_.size());
        std::fprintf(stderr, "\rgbr bench: row %zu/%zu (%s, %zu lights), about %.0f s left   ", rows_.size(),
                     total_rows, row.label.c_str(), row.lights, left);
    }

    Renderer& renderer_;
    const BenchPlan& plan_;
    const RenderOptions& options_;
    const std::chrono::steady_clock::time_point start_;
    std::vector<Row> rows_;
    // label -> light count -> ms per frame measured there (the median; the first frame's alone
    // for a row skipped after it): what --budget-s's estimates start from.
    std::map<std::string, std::map<std::size_t, double>> measured_;
    std::optional<std::pair<std::size_t, double>> last_reference_;  // (lights, seconds)
    std::vector<std::size_t> moving_;  // --shadowed-spots: the lights that move (addShadowedSpots)
    int frame_counter_ = 0;            // frames rendered with moving lights, across rows
    // Per light count: the exact reference at the reduced size (or why there is none) and the
    // ids forward rows borrow at that size.
    std::optional<ChannelImage> reference_;
    std::string reference_note_;
    std::optional<FrameResult> raster_ids_;
};

class BenchCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("bench", "the many-lights benchmark: every strategy x light count, steady-state frames");
        command_->add_option("SCENE", scene_path_, "scene file; omitted: the built-in many-lights scene");
        command_->add_option("--lights", lights_, "light counts, comma-separated (the scene's generators are rescaled)")
            ->capture_default_str();
        command_->add_option("--strategies", strategies_,
                             "strategies, comma-separated: auto (each row: what --lighting auto picks at its light "
                             "count), forward, deferred-naive, volumes, tiled, tiled/cpu, tiled/gpu (tiled with its lights culled "
                             "on the CPU or on the GPU, as --culling: both in one run), clustered")
            ->capture_default_str();
        command_->add_option("--frames", frames_, "timed frames per row (median, min, max)")->capture_default_str()
            ->check(CLI::Range(1, 1000));
        command_->add_option("--warmup", warmup_, "untimed frames before each row (shader JIT, caches)")
            ->capture_default_str()->check(CLI::Range(0, 1000));
        command_->add_option("--out", out_dir_, "folder for bench.json, bench.csv and the plots")->capture_default_str();
        command_->add_option("--budget-s", budget_s_, "skip rows whose time would exceed this many seconds (estimated from the rows measured "
                             "so far, else from a row's first frame)")
            ->capture_default_str();
        command_->add_flag("--error", error_,
                           "also measure each row against the exact CPU reference (--cutoff 0) at --error-size");
        command_->add_option("--error-size", error_size_, "image size of the --error measurement, WxH")
            ->capture_default_str();
        command_->add_flag("--sweep", sweep_,
                           "time against error: every --layouts x --cutoffs x strategy (implies --error)");
        command_->add_option("--layouts", layouts_, "G-buffer layouts of --sweep, comma-separated")
            ->capture_default_str();
        command_->add_option("--shadow-sizes", shadow_sizes_,
                             "shadow map sizes of --sweep over a scene with shadow-casting lights, comma-separated")
            ->capture_default_str();
        command_->add_option("--shadow-filters", shadow_filters_,
                             "shadow filters (hard, pcf) of --sweep over a scene with shadow-casting lights, comma-separated")
            ->capture_default_str();
        command_->add_option("--cutoffs", cutoffs_, "cutoff EPS values of --sweep, comma-separated")
            ->capture_default_str();
        command_->add_option("--shadowed-spots", shadowed_spots_,
                             "N of the scene's spots cast shadows (2048 maps, hard), with an added shadowed "
                             "directional light; they move every frame, so their maps are drawn again each frame "
                             "(with --shadows off: the same lights, casting nothing)")
            ->capture_default_str()->check(CLI::Range(0, kMaxShadowMaps - 1));
        CLI::Option* shard = command_->add_option(
            "--shard", shard_,
            "K/N: run only the K-th of N interleaved parts of the row set (rows i with i % N = K - 1, K from 1), "
            "for a job array; --merge joins the shards' --out folders");
        command_->add_option("--merge", merge_dirs_,
                             "DIR...: join the bench.json of shards of one sweep into --out (bench.json, bench.csv, "
                             "plots); refuses missing or duplicated rows and shards of different sweeps")
            ->excludes(shard);
        addCommonOptions(*command_, options_, {.lighting = false, .samples = false, .explain = false, .stats = false});
        options_.size = "1280x720";
    }

    Result<void> execute() override {
        if (!merge_dirs_.empty()) {
            if (auto ok = checkMergeOptions(); !ok) return ok;
            return mergeBenchShards(merge_dirs_, out_dir_, options_);
        }
        BenchPlan plan;
        if (auto ok = parseAxes(plan); !ok) return ok;
        if (auto ok = prepareOutputFolder(); !ok) return ok;
        auto base = loadBenchScene();
        if (!base) return std::unexpected(base.error());
        if (!plan.own_lights && base->generators.empty())
            return badInput(scene_path_ + ": --lights sets the light count by rescaling the scene's light generators, "
                            "and it has none (its " + std::to_string(base->lights.size()) +
                            " lights are single lights). Drop --lights to time the scene with its own lights, add a "
                            "generator to its \"lights\" (docs/scene-format.md, Generators), or run gbr bench "
                            "without SCENE for the built-in many-lights scene");
        auto render_options = renderOptionsFrom(options_);
        if (!render_options) return std::unexpected(render_options.error());
        if (auto ok = addSweepConfigs(plan, *render_options, *base); !ok) return ok;
        auto context = openContext(options_);
        if (!context) return std::unexpected(context.error());
        // A scene given on the command line keeps its own lights unless --lights rescales them.
        if (plan.own_lights) plan.counts = {base->lights.size()};
        Renderer renderer;  // after the context: it creates GL objects
        BenchRun run(renderer, plan, *render_options);
        for (std::size_t i = 0; i < plan.counts.size(); ++i)
            if (auto ok = run.measureLightCount(*base, plan.counts[i], i); !ok) return ok;
        if (plan.tty) std::fputc('\n', stderr);
        plan_shadows_ = plan.shadows;
        plan_shadowed_spots_ = plan.shadowed_spots;
        printTable(run.rows());
        if (auto ok = writeOutputs(run.rows(), (*context)->backendName(), plan); !ok) return ok;
        // A shard's plots would show a part of the lines; the merge draws the whole sweep's.
        if (plan.shard.count > 1) {
            printNote(options_, "shard " + std::to_string(plan.shard.index) + "/" + std::to_string(plan.shard.count) +
                                    ": " + std::to_string(run.rows().size()) + " of " +
                                    std::to_string(plan.counts.size() * plan.configs.size()) +
                                    " rows; no plots (gbr bench --merge draws them)");
            return {};
        }
        plotBench(out_dir_, options_);
        return {};
    }

private:
    // The light counts, strategies, frames and the error measurement's size, checked before
    // any work.
    Result<void> parseAxes(BenchPlan& plan) {
        auto counts = parseCounts(lights_);
        if (!counts) return std::unexpected(counts.error());
        plan.counts = *counts;
        plan.own_lights = !scene_path_.empty() && command_->count("--lights") == 0;
        auto strategies = parseStrategies(strategies_);
        if (!strategies) return std::unexpected(strategies.error());
        plan.strategies = *strategies;
        if (sweep_) error_ = true;
        if (error_ && (std::sscanf(error_size_.c_str(), "%dx%d", &plan.error_w, &plan.error_h) != 2 ||
                       plan.error_w < 1 || plan.error_h < 1 || plan.error_w > kMaxImageSide ||
                       plan.error_h > kMaxImageSide))
            return badInput("--error-size: expected WxH with sides in 1.." + std::to_string(kMaxImageSide));
        plan.error = error_;
        plan.frames = frames_;
        plan.warmup = warmup_;
        plan.shadowed_spots = shadowed_spots_;
        plan.shadowed_spots_cast = options_.shadows != "off";
        plan.budget_s = budget_s_;
        plan.tty = !options_.quiet && ::isatty(2);
        if (!shard_.empty()) {
            auto shard = parseShard(shard_);
            if (!shard) return std::unexpected(shard.error());
            plan.shard = *shard;
        }
        return {};
    }

    // A merge takes everything from the shards: a run option beside --merge would be silently
    // ignored, so it is refused.
    Result<void> checkMergeOptions() const {
        if (!scene_path_.empty())
            return badInput("--merge: the scene comes from the shards; drop SCENE (" + scene_path_ + ")");
        for (const CLI::Option* option : command_->get_options()) {
            const std::string name = option->get_name();
            if (option->count() == 0 || name == "--merge" || name == "--out" || name == "--quiet" ||
                name == "--verbose" || name == "--help")
                continue;
            return badInput("--merge: " + name + " is a run option; a merge takes the options of its shards "
                            "(only --out, --quiet and --verbose go with --merge)");
        }
        return {};
    }

    Result<void> prepareOutputFolder() const {
        std::error_code ec;
        std::filesystem::create_directories(out_dir_, ec);
        if (ec) return runtimeError("--out " + out_dir_ + ": cannot create the folder: " + ec.message());
        return checkOutputs({{"--out", out_dir_ + "/bench.json"}, {"--out", out_dir_ + "/bench.csv"}});
    }

    // The sweep's axes; without --sweep the one layout and cutoff of the common options.
    Result<void> addSweepConfigs(BenchPlan& plan, const RenderOptions& options, const Scene& scene) const {
        std::vector<GBufferLayoutKind> layouts{options.gbuffer};
        plan.shadows = castsShadows(scene) || (plan.shadowed_spots > 0 && plan.shadowed_spots_cast);
        // SPEC 9: with shadow-casting lights the sweep adds map size and filter; a scene
        // without one keeps exactly the rows it had (shadow_map 0).
        std::vector<std::pair<int, ShadowFilter>> shadow_axes{{0, ShadowFilter::Hard}};
        if (sweep_) {
            // Checked whether or not the scene casts, so a typo never waits for a scene with shadows.
            auto sizes = parseShadowSizes(shadow_sizes_);
            if (!sizes) return std::unexpected(sizes.error());
            auto filters = parseShadowFilters(shadow_filters_);
            if (!filters) return std::unexpected(filters.error());
            if (plan.shadows) shadow_axes.clear();
            for (int size : *sizes)
                for (ShadowFilter filter : *filters)
                    if (plan.shadows) shadow_axes.push_back({size, filter});
        }
        plan.cutoffs = {options.cutoff};
        if (sweep_) {
            auto l = parseLayouts(layouts_);
            if (!l) return std::unexpected(l.error());
            auto c = parseCutoffs(cutoffs_);
            if (!c) return std::unexpected(c.error());
            layouts = *l;
            plan.cutoffs = *c;
        }
        for (GBufferLayoutKind layout : layouts)
            for (double cutoff : plan.cutoffs)
                for (auto [size, filter] : shadow_axes)
                    for (const StrategyItem& item : plan.strategies)
                        plan.configs.push_back({item.strategy, item.culling, layout, cutoff, size, filter});
        return {};
    }

    Result<Scene> loadBenchScene() {
        if (!scene_path_.empty()) {
            auto scene = loadSceneForCommand(scene_path_, options_);
            if (!scene) return scene;
            // Read again for the sweep's identity only once it has loaded (so it is readable).
            auto bytes = readFileCapped(scene_path_, kMaxSceneFileBytes);
            if (!bytes) return std::unexpected(bytes.error());
            scene_hash_ = fnv1a64(*bytes);
            return scene;
        }
        const auto text = findResource("scenes/many-lights.json");
        if (!text) return runtimeError("internal: the built-in many-lights scene is not embedded");
        scene_hash_ = fnv1a64(*text);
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
        if (auto chosen = chooseCamera(*scene, options_.camera, true); !chosen) return std::unexpected(chosen.error());
        applyShadowOption(*scene, options_);
        return scene;
    }

    static std::string passList(const Row& r, const char* separator, const char* format) {
        std::string out;
        for (const auto& [p, ms] : r.pass_ms) {
            char item[96];
            std::snprintf(item, sizeof item, format, p.c_str(), ms);
            out += (out.empty() ? "" : separator) + std::string(item);
        }
        return out;
    }

    static double efficiency(const Row& r) { return r.evaluated ? double(r.oracle) / double(r.evaluated) : 0.0; }

    // An auto row shows what it chose: "auto=tiled/full/0.001".
    static std::string displayLabel(const Row& r) {
        if (r.strategy != "auto" || r.auto_choice.empty()) return r.label;
        return "auto=" + r.auto_choice + r.label.substr(r.strategy.size());
    }

    void printTable(const std::vector<Row>& rows) const {
        std::printf("%-32s %8s %10s %10s %10s %7s %11s %14s %14s %6s", "strategy/layout/cutoff", "lights",
                    "median_ms", "min_ms", "max_ms", "max/min", "readback_ms", "evaluated", "oracle", "eff");
        if (error_) std::printf(" %10s %8s", "rel_rmse", "psnr_db");
        const bool shadow_column = error_ && plan_shadows_;
        if (shadow_column) std::printf(" %13s", "misclassified");
        const bool map_columns = plan_shadowed_spots_ > 0;
        if (map_columns) std::printf(" %6s %9s", "maps", "ms/map");
        std::printf("  %s\n", "passes (median ms)");
        std::size_t noisy = 0;
        for (const Row& r : rows) {
            const std::string label = displayLabel(r);
            if (r.skipped) {
                std::printf("%-32s %8zu  %s\n", label.c_str(), r.lights, r.note.c_str());
                continue;
            }
            noisy += r.noisy();
            std::printf("%-32s %8zu %10.1f %10.1f %10.1f %7.2f %11.2f %14llu %14llu %6.3f", label.c_str(), r.lights,
                        r.median_ms, r.min_ms, r.max_ms, r.spread(), r.readback_ms, (unsigned long long)r.evaluated,
                        (unsigned long long)r.oracle, efficiency(r));
            if (error_ && r.error) std::printf(" %10.3g %8.1f", r.error->relative_rmse, r.error->psnr_db);
            else if (error_) std::printf(" %10s %8s", "-", "-");
            if (shadow_column && r.error && r.error->shadow) std::printf(" %13zu", r.error->shadow->misclassified_pixels);
            else if (shadow_column) std::printf(" %13s", "-");
            if (map_columns) {
                std::printf(" %6.1f", r.shadow_maps_rendered.value_or(0.0));
                if (r.shadow_ms_per_map) std::printf(" %9.2f", *r.shadow_ms_per_map);
                else std::printf(" %9s", "-");
            }
            std::printf("  %s%s\n", passList(r, " ", "%s %.1f").c_str(), r.noisy() ? "  NOISY" : "");
        }
        for (const Row& r : rows)
            if (!r.error_note.empty()) {
                std::printf("%zu lights: %s\n", r.lights, r.error_note.c_str());
                break;
            }
        if (noisy > 0)
            std::printf("%zu of %zu rows NOISY: their slowest frame took more than %.1f times their fastest "
                        "(max/min); rerun with more --frames, or on a quieter machine, before comparing them\n",
                        noisy, rows.size(), Row::kNoisySpread);
    }

    // Non-finite numbers (an identical pair's PSNR) become null, as in gbr diff --json.
    static nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

    static nlohmann::json errorJson(const Row& r) {
        if (!r.error) return nlohmann::json();
        const ImageMetrics& e = *r.error;
        return {{"relative_rmse", finiteOrNull(e.relative_rmse)}, {"rmse", e.rmse}, {"max_abs", e.max_abs},
                {"psnr_db", finiteOrNull(e.psnr_db)}, {"pixels_over_one_step", e.pixels_over_one_step},
                {"compared_pixels", e.compared_pixels}, {"coverage_mismatch_share", e.coverage_mismatch_share},
                {"nan_pixels", e.nonfinite_a.nan_pixels}, {"inf_pixels", e.nonfinite_a.inf_pixels}};
    }

    // SPEC 9's shadow error column: GL's shadowed against the reference's, as gbr diff counts it.
    static nlohmann::json shadowErrorJson(const Row& r) {
        if (!r.error || !r.error->shadow) return nlohmann::json();
        const ShadowMetrics& s = *r.error->shadow;
        return {{"band_px", s.band_px}, {"compared_pixels", s.compared_pixels},
                {"shadowed_pixels_reference", s.shadowed_pixels_b}, {"misclassified_pixels", s.misclassified_pixels},
                {"misclassified_outside_band", s.misclassified_outside_band}};
    }

    // The shard's rows (all rows without --shard), each with its index in the whole row set,
    // and what a merge checks them against (cli/bench_merge.h).
    Result<void> writeOutputs(const std::vector<Row>& rows, const std::string& backend, const BenchPlan& plan) {
        nlohmann::json json_rows = nlohmann::json::array();
        for (const Row& r : rows) {
            nlohmann::json row = {{"index", r.index}, {"strategy", r.strategy}, {"layout", r.layout},
                                  {"cutoff", r.cutoff}, {"label", r.label}, {"lights", r.lights},
                                  {"skipped", r.skipped}, {"note", r.note}, {"median_ms", r.median_ms},
                                  {"min_ms", r.min_ms}, {"max_ms", r.max_ms}, {"max_over_min", r.spread()}, {"readback_ms", r.readback_ms},
                                  {"noisy", r.noisy()}, {"pass_ms", r.pass_ms}, {"evaluated_pairs", r.evaluated},
                                  {"oracle_pairs", r.oracle}, {"efficiency", efficiency(r)},
                                  {"gbuffer_bytes_per_pixel", r.gbuffer_bytes}, {"gl_target_bytes", r.target_bytes},
                                  {"auto_choice", r.auto_choice}, {"error", errorJson(r)}};
            // The plot script reads the relative RMSE at the top level of a row.
            if (r.error && std::isfinite(r.error->relative_rmse)) row["relative_rmse"] = r.error->relative_rmse;
            // Tiled rows: where the lights were culled; with culling_axis the row was asked for
            // as tiled/cpu or tiled/gpu, and tables and plots name it so.
            if (!r.culling.empty()) {
                row["culling"] = r.culling;
                row["culling_axis"] = r.culling_axis;
            }
            if (!r.error_note.empty()) row["error_note"] = r.error_note;
            if (r.shadow_maps_rendered) {
                row["shadow_maps_rendered"] = *r.shadow_maps_rendered;
                row["shadow_ms_per_map"] = r.shadow_ms_per_map ? nlohmann::json(*r.shadow_ms_per_map) : nlohmann::json();
            }
            if (r.shadow_map > 0) {
                row["shadow_map"] = r.shadow_map;
                row["shadow_filter"] = r.shadow_filter;
                row["shadow_error"] = shadowErrorJson(r);
            }
            json_rows.push_back(row);
        }
        nlohmann::json doc = {{"backend", backend}, {"size", options_.size}, {"frames", frames_},
                              {"warmup", warmup_}, {"cutoff", options_.cutoff}, {"rows", json_rows}};
        if (error_) doc["error_size"] = error_size_;
        doc["row_set"] = {{"rows", plan.counts.size() * plan.configs.size()}, {"sweep", sweepIdentity(plan)}};
        doc["shard"] = {{"index", plan.shard.index}, {"count", plan.shard.count}};
        return writeBenchFiles(out_dir_, doc);
    }

    // Everything that decides which rows the run has and what they measure: two shards of one
    // sweep agree on all of it (the scene by its content, so a path spelt otherwise on another
    // node still matches), and a merge refuses shards that do not.
    nlohmann::json sweepIdentity(const BenchPlan& plan) const {
        return {{"scene", scene_path_.empty() ? "(built-in many-lights scene)" : scene_path_},
                {"scene_fnv1a64", scene_hash_},
                {"lights", plan.own_lights ? "(the scene's own)" : lights_},
                {"strategies", strategies_},
                {"frames", frames_},
                {"warmup", warmup_},
                {"shadowed_spots", shadowed_spots_},
                {"shadows", options_.shadows},
                {"budget_s", budget_s_},
                {"error", error_ ? error_size_ : ""},
                {"sweep", sweep_ ? layouts_ + " x " + cutoffs_ : ""},
                {"shadow_sweep", sweep_ && plan.shadows ? shadow_sizes_ + " x " + shadow_filters_ : ""},
                {"size", options_.size},
                {"cutoff", options_.cutoff},
                {"gbuffer", options_.gbuffer},
                {"tile_size", options_.tile_size},
                {"culling", options_.culling},
                {"camera", options_.camera},
                {"allow_energy_gain", options_.allow_energy_gain},
                {"gbr", GBR_VERSION}};
    }

    std::string scene_path_;
    std::string lights_ = "1,16,256,1024,4096,16384,65536";
    std::string strategies_ = "forward,deferred-naive,volumes,tiled,clustered";
    int frames_ = 5;
    int warmup_ = 2;
    int shadowed_spots_ = 0;
    std::string out_dir_ = "bench";
    std::string shadow_sizes_ = "512,1024,2048,4096";
    std::string shadow_filters_ = "hard,pcf";
    bool plan_shadows_ = false;
    int plan_shadowed_spots_ = 0;
    double budget_s_ = 120.0;
    bool error_ = false;
    std::string error_size_ = "320x180";
    bool sweep_ = false;
    std::string layouts_ = "full,compact";
    std::string cutoffs_ = "0,1e-4,1e-3,1e-2";
    std::string shard_;                    // --shard K/N; empty: the whole row set
    std::vector<std::string> merge_dirs_;  // --merge DIR...
    std::string scene_hash_;               // fnv1a64 of the scene file's bytes
    CommonOptions options_;
};

}  // namespace

std::unique_ptr<Subcommand> makeBenchCommand() { return std::make_unique<BenchCommand>(); }

}  // namespace gbr::cli
