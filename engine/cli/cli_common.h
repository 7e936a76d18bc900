// What the subcommands share: the common options of SPEC 1, messages, the GL context, the
// scene, and the exit-code mapping of Result errors.
#pragma once

#include "platform/gl_context.h"
#include "frame/frame_plan.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "util/error.h"
#include "util/progress.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace gbr::cli {

struct CommonOptions {
    std::string size;  // "WxH"
    std::string backend = "auto";
    std::string lighting = "auto";
    std::string gbuffer = "full";
    double cutoff = 1e-3;
    int tile_size = 16;  // --tile-size: tiled and clustered, pixels per tile side
    std::string culling = "auto";  // --culling auto|cpu|gpu: where tiled culls its lights
    bool explain = false;
    std::string stats_path;
    bool quiet = false;
    bool verbose = false;
    bool allow_energy_gain = false;
    std::string camera;  // --camera NAME|INDEX|auto; "" = the file's own choice
    int samples = 1;     // --samples N: N x N per pixel
    std::string exposure;  // --exposure X|auto (PNG outputs, the viewer); "" = the scene's
    std::string shadows = "scene";  // --shadows scene|on|off (SPEC 4.5, scene/shadow_mode.h)
    int shadow_budget_mb = 512;     // --shadow-budget MB: GL shadow maps' memory (SPEC 4.5)
};

// Which of the common options a subcommand takes: only those it acts on, so that its --help
// lists nothing it ignores or refuses (tests/cli/test_help_options.sh runs every one).
struct CommonOptionSet {
    bool gl = true;        // --backend, --tile-size, --culling, --gbuffer: the GL renderer runs
    bool lighting = true;  // with gl: --lighting (bench has --strategies instead)
    bool forward = true;   // --lighting offers forward (a dump reads a G-buffer, which forward lacks)
    bool samples = true;  // --samples
    bool explain = true;  // --explain: a frame plan is printed
    bool stats = true;    // --stats: a frame's timings and counters are written
    bool exposure = false;  // --exposure: the command makes display values (render's PNG, view)
};

// Adds the common options `set` names to a subcommand (--size, --cutoff, --camera, --quiet,
// --verbose and --allow-energy-gain always).
void addCommonOptions(CLI::App& command, CommonOptions& options, CommonOptionSet set = {});

// Messages: errors always, warnings unless --quiet, notes only with --verbose.
void printError(const Error& error);
void printWarning(const CommonOptions& options, const std::string& message);
void printNote(const CommonOptions& options, const std::string& message);

// Loads SCENE (or the built-in showcase when empty), applies --size, then --camera (the
// framing camera fits the final size) and checks --samples against it. Prints its warnings
// and notes.
Result<Scene> loadSceneForCommand(const std::string& path, const CommonOptions& options);

Result<RenderOptions> renderOptionsFrom(const CommonOptions& options);

// "a,b,,c" -> {"a", "b", "c"}: the items of a comma-separated list (--layers), empty ones dropped.
std::vector<std::string> splitCommas(const std::string& text);

// --shadows (SPEC 1, 4.5) applied to a loaded scene; loadSceneForCommand calls it, and so
// must any command that builds its scene another way (bench's built-in scene).
void applyShadowOption(Scene& scene, const CommonOptions& options);

// --cutoff EPS: a finite number >= 0; the message repeats what was given ("got nan").
Result<void> checkCutoff(double cutoff);

// --exposure X|auto (SPEC 1): X, a finite number > 0, replaces the scene's exposure when the
// scene is loaded (loadSceneForCommand); `auto` is decided on the rendered frame by
// applyAutoExposure. A bad value is BadInput.
struct ExposureChoice {
    bool automatic = false;
    std::optional<double> value;  // a number given
};
Result<ExposureChoice> exposureChoice(const CommonOptions& options);

// --exposure auto: sets `image.exposure` to image/tonemap.h's autoExposure factor of `radiance`
// (left as it is, with a note, when no pixel is lit) and says the factor with --verbose.
void applyAutoExposure(const ImageRGBA& radiance, ImageSettings& image, const CommonOptions& options);

// A glTF scene with its own KHR_lights_punctual lights, written to PNG at the scene's exposure
// (no --exposure): warns once when more than kClipWarnShare of the lit pixels clip to white,
// suggesting --exposure auto (glTF's candela and lux are taken as gbr's units, docs/gltf.md).
inline constexpr double kClipWarnShare = 0.05;
void warnIfPhotometricClips(const Scene& scene, const ImageRGBA& radiance, const CommonOptions& options);

// A current headless context for --backend; lists every attempt with --verbose.
Result<std::unique_ptr<GlContext>> openContext(const CommonOptions& options);

int exitCode(const Error& error);

// Checks every output path (option name, path; empty paths are skipped) with checkOutputPath
// before any work, so a bad one fails at once; the message starts with the option.
Result<void> checkOutputs(std::initializer_list<std::pair<const char*, std::string>> outputs);

// The progress line of a render or dump (util/progress.h): loading, uploading, every pass of
// the frame, resolving the samples and writing the output, each named while it runs. Its
// units are microseconds of work: done is the time so far, and the total adds what is left as
// measured on the frame's passes that finished (their mean, times the passes left plus one
// for each step after them). Loading and uploading say nothing about the frame's cost, so
// until a pass has finished the line shows 0% and no estimate rather than a guess.
class CommandProgress {
public:
    CommandProgress(std::string label, const CommonOptions& options);
    // The next step begins (the one before it is done).
    void begin(std::string stage);
    // Renderer::PassObserver: pass `index` of `count` begins.
    void beginPass(const std::string& pass, std::size_t index, std::size_t count);
    void finish();

private:
    double elapsedUs() const;
    void report(std::string stage);
    ProgressReporter reporter_;
    std::chrono::steady_clock::time_point start_;
    std::size_t steps_after_passes_;  // (resolve), write
    std::size_t steps_after_done_ = 0;
    std::size_t passes_ = 0;          // the frame's pass count, known at its first pass
    std::size_t passes_done_ = 0;
    double passes_start_us_ = 0.0;    // when the first pass began
    double passes_us_ = 0.0;          // the time the finished passes took together
    bool after_passes_ = false;       // a step after the frame's passes runs
};

// One frame for a command: prints the plan with --explain, opens the context, renders (at
// --samples times the size, then resolved: render/supersample.h) and prints the frame's
// warnings. The context stays alive with the frame (for GL info).
struct RenderedFrame {
    std::unique_ptr<GlContext> context;
    FrameResult frame;
};
Result<RenderedFrame> renderForCommand(const Scene& scene, const RenderOptions& render_options,
                                       const CommonOptions& options,
                                       CommandProgress* progress = nullptr);

}  // namespace gbr::cli
