#include "cli/cli_common.h"

#include "gl/debug_output.h"
#include "image/image.h"
#include "render/supersample.h"
#include "scene/camera_choice.h"
#include "scene/scene_loader.h"
#include "scene/shadow_mode.h"
#include "util/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace gbr::cli {

void addCommonOptions(CLI::App& command, CommonOptions& o, CommonOptionSet set) {
    command.add_option("--size", o.size, "image size WxH, overriding the scene's (1..16384 each)");
    command.add_option("--cutoff", o.cutoff,
                       "light cutoff EPS (SPEC 4.4): a light counts as zero where max(intensity)/D(d) < EPS; 0 = exact")
        ->capture_default_str();
    command.add_flag("--allow-energy-gain", o.allow_energy_gain,
                     "accept materials with k_ambient + k_diffuse + k_specular > 1");
    CLI::Option* quiet = command.add_flag("-q,--quiet", o.quiet, "print errors only");
    CLI::Option* verbose = command.add_flag("-v,--verbose", o.verbose, "print what was decided and why");
    quiet->excludes(verbose);  // one asks for less, the other for more: refuse, exit 2
    command.add_option("--camera", o.camera,
                       "camera: a glTF camera's NAME or INDEX, or auto (the framing camera); "
                       "default: the file's first camera, else auto");
    command.add_option("--shadows", o.shadows,
                       "which lights cast shadows: scene (each light's shadow key; glTF lights none), on (every "
                       "point, spot and directional light), off (none)")
        ->check(CLI::IsMember({"scene", "on", "off"}))
        ->capture_default_str();
    if (set.samples)
        command.add_option("--samples", o.samples,
                           "anti-aliasing: N x N samples per pixel on a regular grid, averaged "
                           "(1.." + std::to_string(kMaxSamples) + ")")
            ->capture_default_str();
    if (set.gl) {
        command.add_option("--backend", o.backend, "GL context: auto (EGL device, EGL surfaceless, OSMesa), egl, osmesa")
            ->check(CLI::IsMember({"auto", "egl", "osmesa"}))
            ->capture_default_str();
        std::vector<std::string> strategies{"auto", "forward", "deferred-naive", "volumes", "tiled", "clustered"};
        if (!set.forward) strategies.erase(strategies.begin() + 1);
        std::string listed;
        for (const std::string& s : strategies) listed += (listed.empty() ? "" : ", ") + s;
        if (set.lighting) {
            CLI::Option* lighting = command.add_option(
                "--lighting", o.lighting,
                "lighting strategy: " + listed + (set.forward ? "" : " (not forward: it has no G-buffer to read)"));
            // Refused with the reason, before the plain "not one of" (the help lists no forward).
            if (!set.forward)
                lighting->check(CLI::Validator(
                    [](std::string& value) {
                        return value == "forward" ? std::string("'forward' has no G-buffer, which this command reads; "
                                                                "use deferred-naive, volumes, tiled or clustered")
                                                  : std::string();
                    },
                    "", "no-forward"));
            lighting->check(CLI::IsMember(strategies))->capture_default_str();
        }
        command.add_option("--tile-size", o.tile_size,
                           "tiled and clustered: pixels per tile side (smaller tiles: tighter lists, more cells to bin)")
            ->check(CLI::IsMember({4, 8, 16, 32}))
            ->capture_default_str();
        command.add_option("--culling", o.culling,
                           "tiled: where the lights are culled: cpu (depth read back, lights binned on the CPU), gpu "
                           "(a compute shader per tile culls and shades, no readback) or auto (cpu: measured faster on llvmpipe)")
            ->check(CLI::IsMember({"auto", "cpu", "gpu"}))
            ->capture_default_str();
        command.add_option("--gbuffer", o.gbuffer,
                           "G-buffer layout: full (32-bit floats, 52 bytes/pixel: the accuracy baseline) or compact "
                           "(16 bytes/pixel: octahedral normal, 8-bit sRGB albedo, position from depth)")
            ->check(CLI::IsMember({"full", "compact"}))
            ->capture_default_str();
        command.add_option("--shadow-budget", o.shadow_budget_mb,
                           "memory for GL shadow maps in MB (SPEC 4.5): past it the largest maps are halved, then "
                           "the last lights get none; --explain names them")
            // Not CLI::Range: its "INT in [0 - 1048576]" would take the place of the type and default in --help.
            ->check(CLI::Validator(
                [](std::string& value) {
                    const bool digits = !value.empty() && value.size() <= 7 &&
                                        std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
                    return digits && std::stol(value) <= (1L << 20)
                               ? std::string()
                               : "must be a whole number of MB in 0..1048576, got '" + value + "'";
                },
                "", "shadow-budget"))
            ->capture_default_str();
    }
    if (set.explain)
        command.add_flag("--explain", o.explain, "print the frame plan (passes, attachments, variants, lights) first");
    if (set.stats) command.add_option("--stats", o.stats_path, "write timings and counters of the run to FILE.json");
    if (set.exposure)
        command.add_option("--exposure", o.exposure,
                           "X or auto: multiplies the linear radiance by X (> 0) before the tonemap of the displayed "
                           "image, overriding the scene's exposure; auto maps the 99th percentile of the lit pixels' "
                           "luminance to 0.9 (--verbose says the factor); an EXR output stays linear and warns");
}

// On a terminal a message may arrive while a progress line is shown (util/progress.h): it
// erases that line first, and the progress is drawn again below it at its next update.
static const char* clearProgressLine() {
    static const bool terminal = ::isatty(STDERR_FILENO) == 1;
    return terminal ? "\r\x1b[K" : "";
}

void printError(const Error& error) {
    // One problem per line (scene validation reports them all), each with the prefix.
    std::size_t start = 0;
    do {
        const std::size_t end = std::min(error.message.find('\n', start), error.message.size());
        std::fprintf(stderr, "%sgbr: error: %.*s\n", clearProgressLine(), int(end - start),
                     error.message.data() + start);
        start = end + 1;
    } while (start < error.message.size());
}

void printWarning(const CommonOptions& o, const std::string& message) {
    if (!o.quiet) std::fprintf(stderr, "%sgbr: warning: %s\n", clearProgressLine(), message.c_str());
}

void printNote(const CommonOptions& o, const std::string& message) {
    if (o.verbose && !o.quiet) std::fprintf(stderr, "%sgbr: %s\n", clearProgressLine(), message.c_str());
}

int exitCode(const Error& error) { return int(error.code); }

// The file a path names, for telling two spellings of one output apart ("a.exr", "./a.exr").
// absolute() first: libstdc++'s weakly_canonical leaves a relative path with no existing
// prefix as it is.
static std::filesystem::path resolved(const std::string& path) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    return std::filesystem::weakly_canonical(ec ? std::filesystem::path(path) : absolute, ec);
}

Result<void> checkOutputs(std::initializer_list<std::pair<const char*, std::string>> outputs) {
    for (auto it = outputs.begin(); it != outputs.end(); ++it) {
        const auto& [option, path] = *it;
        if (path.empty()) continue;
        for (auto earlier = outputs.begin(); earlier != it; ++earlier)
            if (!earlier->second.empty() && resolved(earlier->second) == resolved(path))
                return badInput(std::string(option) + " " + path + ": is the " + earlier->first +
                                " output too; give another file");
        if (auto ok = checkOutputPath(path); !ok)
            return fail(ok.error().code, std::string(option) + " " + ok.error().message);
    }
    return {};
}

// 0.0123, 73.2, 1e+03: four significant digits, as a user reads a factor.
static std::string shortNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

Result<ExposureChoice> exposureChoice(const CommonOptions& o) {
    ExposureChoice choice;
    if (o.exposure.empty()) return choice;
    if (o.exposure == "auto") {
        choice.automatic = true;
        return choice;
    }
    char* end = nullptr;
    const double value = std::strtod(o.exposure.c_str(), &end);
    if (end == o.exposure.c_str() || *end != '\0' || !std::isfinite(value) || !(value > 0.0))
        return badInput("--exposure: expected a finite number > 0 or auto, got '" + o.exposure + "'");
    choice.value = value;
    return choice;
}

void applyAutoExposure(const ImageRGBA& radiance, ImageSettings& image, const CommonOptions& o) {
    const auto exposure = autoExposure(radiance);
    if (!exposure) {
        printNote(o, "--exposure auto: no lit pixel, the exposure stays " + shortNumber(image.exposure));
        return;
    }
    image.exposure = exposure->factor;
    printNote(o, "--exposure auto: factor " + shortNumber(exposure->factor) + " (the 99th percentile of " +
                     std::to_string(exposure->lit_pixels) + " lit pixels' luminance, " +
                     shortNumber(exposure->percentile_luminance) + ", maps to " +
                     shortNumber(kAutoExposureTarget) + ")");
}

void warnIfPhotometricClips(const Scene& scene, const ImageRGBA& radiance, const CommonOptions& o) {
    const std::string ext = std::filesystem::path(scene.source).extension().string();
    const bool gltf = ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB";
    if (!gltf || scene.default_lights || scene.lights.empty() || !o.exposure.empty()) return;
    std::size_t lit = 0, clipped = 0;
    for (std::size_t i = 0; i + 3 < radiance.pixels.size(); i += 4) {
        const float* p = &radiance.pixels[i];
        if (!(p[3] > 0.0f) || !(luminance(p[0], p[1], p[2]) > 0.0)) continue;
        ++lit;
        // The display value reaches white in some channel (every operator gives 1 at +inf; clamp
        // and aces before that).
        if (toneMap(std::max({p[0], p[1], p[2]}), {scene.image.tonemap, scene.image.exposure}) >= 1.0 - 0.5 / 255.0)
            ++clipped;
    }
    if (lit == 0 || double(clipped) <= kClipWarnShare * double(lit)) return;
    printWarning(o, scene.source + ": " + std::to_string((100 * clipped + lit / 2) / lit) +
                        "% of the lit pixels are white at exposure " + shortNumber(scene.image.exposure) +
                        " (KHR_lights_punctual intensities are candela and lux, taken as gbr's units); "
                        "try --exposure auto");
}

Result<Scene> loadSceneForCommand(const std::string& path, const CommonOptions& o) {
    auto exposure = exposureChoice(o);
    if (!exposure) return std::unexpected(exposure.error());
    Scene scene;
    if (path.empty()) {
        scene = builtinShowcaseScene();
        printNote(o, "no SCENE given: rendering the built-in showcase scene");
    } else {
        auto loaded = loadScene(path, LoadOptions{o.allow_energy_gain});
        if (!loaded) return loaded;
        scene = std::move(*loaded);
    }
    if (!o.size.empty()) {
        static const std::regex kSize(R"(^([0-9]{1,6})x([0-9]{1,6})$)");
        std::smatch m;
        if (!std::regex_match(o.size, m, kSize))
            return badInput("--size: expected WxH such as 320x180, got '" + o.size + "'");
        const int w = std::stoi(m[1]), h = std::stoi(m[2]);
        if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
            return badInput("--size: each side must be in 1.." + std::to_string(kMaxImageSide) +
                            ", got " + o.size);
        scene.image.width = w;
        scene.image.height = h;
    }
    if (exposure->value) scene.image.exposure = *exposure->value;
    // After the camera: choosing it (re)makes the default rig of a file without lights, and
    // --shadows must apply to the rig's key light as to every other light.
    if (auto chosen = chooseCamera(scene, o.camera, !o.size.empty()); !chosen)
        return std::unexpected(chosen.error());
    applyShadowOption(scene, o);
    if (auto ok = checkSamples(o.samples, scene.image.width, scene.image.height); !ok)
        return std::unexpected(ok.error());
    for (const std::string& w : scene.warnings) printWarning(o, w);
    for (const std::string& n : scene.notes) printNote(o, n);
    return scene;
}

std::vector<std::string> splitCommas(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

void applyShadowOption(Scene& scene, const CommonOptions& o) {
    // CLI11 has checked the name; an unknown one (a caller outside CLI11) keeps the scene's.
    applyShadowMode(scene, shadowModeFromName(o.shadows).value_or(ShadowMode::Scene));
}

Result<void> checkCutoff(double cutoff) {
    if (std::isfinite(cutoff) && cutoff >= 0.0) return {};
    char got[32];
    std::snprintf(got, sizeof got, "%g", cutoff);
    return badInput(std::string("--cutoff: must be a finite number >= 0, got ") + got);
}

Result<RenderOptions> renderOptionsFrom(const CommonOptions& o) {
    RenderOptions r;
    if (auto strategy = strategyFromName(o.lighting)) r.strategy = *strategy;
    else return badInput("--lighting " + o.lighting + ": unknown strategy (available: auto, forward, deferred-naive, volumes, tiled, clustered)");
    if (o.gbuffer == "compact") r.gbuffer = GBufferLayoutKind::Compact;
    else if (o.gbuffer != "full") return badInput("--gbuffer " + o.gbuffer + ": unknown layout (available: full, compact)");
    if (auto ok = checkCutoff(o.cutoff); !ok) return std::unexpected(ok.error());
    r.cutoff = o.cutoff;
    r.tile_size = o.tile_size;
    if (auto culling = cullingFromName(o.culling)) r.culling = *culling;
    else return badInput("--culling " + o.culling + ": unknown culling (available: auto, cpu, gpu)");
    r.shadow_budget_bytes = std::size_t(o.shadow_budget_mb) << 20;
    return r;
}

Result<std::unique_ptr<GlContext>> openContext(const CommonOptions& o) {
    ContextOptions c;
    c.backend = o.backend == "egl" ? Backend::Egl : o.backend == "osmesa" ? Backend::OsMesa : Backend::Auto;
#ifdef GBR_GL_DEBUG
    c.debug = true;
#endif
    std::vector<std::string> attempts;
    auto context = createHeadlessContext(c, &attempts);
    for (const std::string& a : attempts) printNote(o, "backend " + a);
    if (context && c.debug) gl::enableDebugOutput();
    return context;
}

CommandProgress::CommandProgress(std::string label, const CommonOptions& options)
    : reporter_(std::move(label), 0, options.quiet),
      start_(std::chrono::steady_clock::now()),
      steps_after_passes_(options.samples > 1 ? 2 : 1) {}

double CommandProgress::elapsedUs() const {
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start_).count();
}

// ProgressReporter extrapolates its done/total at the pace so far: with done = the time so far
// its estimate is exactly total - done, the time left measured here.
void CommandProgress::report(std::string stage) {
    if (passes_done_ == 0) {
        reporter_.step(0, 1, std::move(stage));
        return;
    }
    const double pass_us = passes_us_ / double(passes_done_);
    const std::size_t steps_left = (passes_ - passes_done_) + (steps_after_passes_ - steps_after_done_);
    const double done = elapsedUs();
    reporter_.step(std::uint64_t(done), std::uint64_t(done + pass_us * double(steps_left)), std::move(stage));
}

void CommandProgress::begin(std::string stage) {
    if (passes_ > 0) {  // the frame's passes are over: the last one has finished
        if (after_passes_) ++steps_after_done_;
        else passes_us_ = elapsedUs() - passes_start_us_, passes_done_ = passes_;
        after_passes_ = true;
    }
    report(std::move(stage));
}

void CommandProgress::beginPass(const std::string& pass, std::size_t index, std::size_t count) {
    if (index == 0) passes_start_us_ = elapsedUs();
    passes_ = count;
    passes_done_ = index;
    passes_us_ = elapsedUs() - passes_start_us_;
    report(pass + " pass");
}

void CommandProgress::finish() {
    const auto done = std::uint64_t(elapsedUs()) + 1;
    reporter_.step(done, done, "");
    reporter_.finish();
}

Result<RenderedFrame> renderForCommand(const Scene& scene, const RenderOptions& render_options,
                                       const CommonOptions& options, CommandProgress* progress) {
    const int samples = options.samples;
    // The plan printed is the frame's: at the large size when supersampling.
    Scene planned_scene;
    const Scene* plan_of = &scene;
    if (options.explain && samples > 1) {
        planned_scene = scene;
        planned_scene.image = supersampledImage(scene.image, samples);
        plan_of = &planned_scene;
    }
    if (options.explain) {
        auto plan = Renderer::plan(*plan_of, render_options);
        if (!plan) return std::unexpected(plan.error());
        std::fputs(plan->explain().c_str(), stdout);
    }
    auto context = openContext(options);
    if (!context) return std::unexpected(context.error());
    Renderer renderer;
    if (progress) {
        progress->begin("uploading the scene");
        renderer.setPassObserver([progress](const std::string& pass, std::size_t index, std::size_t count) {
            progress->beginPass(pass, index, count);
        });
    }
    if (samples > 1)
        printNote(options, "--samples " + std::to_string(samples) + ": rendering " +
                               std::to_string(scene.image.width * samples) + "x" +
                               std::to_string(scene.image.height * samples) + ", resolved to " +
                               std::to_string(scene.image.width) + "x" +
                               std::to_string(scene.image.height));
    auto frame = renderSupersampled(renderer, scene, render_options, samples, [&] {
        if (progress)
            progress->begin("resolving " + std::to_string(samples) + "x" + std::to_string(samples) +
                            " samples");
    });
    if (!frame) return std::unexpected(frame.error());
    for (const std::string& w : frame->plan.warnings) printWarning(options, w);
    // The lists exist only once the frame ran: --explain's light counts per cell come after it.
    if (options.explain && frame->culling.cells > 0)
        std::printf("light lists (this frame, culled on the %s): %zu cells, %zu listed pairs, %.2f lights per occupied cell on "
                    "average, at most %zu; %llu pixel-light pairs evaluated\n",
                    frame->culling.culling == LightCulling::Gpu ? "GPU" : "CPU", frame->culling.cells,
                    frame->culling.listed_pairs, frame->culling.average_list,
                    frame->culling.max_list, (unsigned long long)frame->pixel_light_pairs);
    return RenderedFrame{std::move(*context), std::move(*frame)};
}

}  // namespace gbr::cli
