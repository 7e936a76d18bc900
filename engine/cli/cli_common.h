// What the subcommands share: the common options of SPEC 1, messages, the GL context, the
// scene, and the exit-code mapping of Result errors.
#pragma once

#include "platform/gl_context.h"
#include "frame/frame_plan.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "util/error.h"

#include <CLI/CLI.hpp>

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
    bool explain = false;
    std::string stats_path;
    bool quiet = false;
    bool verbose = false;
    bool allow_energy_gain = false;
};

// Adds the common options to a subcommand. `rendering` adds the ones that only matter when
// the GL renderer runs (backend, lighting, gbuffer); `writes_output` adds --explain and
// --stats, which only mean something for a command that renders a frame.
void addCommonOptions(CLI::App& command, CommonOptions& options, bool rendering,
                      bool writes_output = true);

// Messages: errors always, warnings unless --quiet, notes only with --verbose.
void printError(const Error& error);
void printWarning(const CommonOptions& options, const std::string& message);
void printNote(const CommonOptions& options, const std::string& message);

// Loads SCENE (or the built-in showcase when empty) and applies --size. Prints its warnings
// and notes.
Result<Scene> loadSceneForCommand(const std::string& path, const CommonOptions& options);

Result<RenderOptions> renderOptionsFrom(const CommonOptions& options);

// A current headless context for --backend; lists every attempt with --verbose.
Result<std::unique_ptr<GlContext>> openContext(const CommonOptions& options);

int exitCode(const Error& error);

// Checks every output path (option name, path; empty paths are skipped) with checkOutputPath
// before any work, so a bad one fails at once; the message starts with the option.
Result<void> checkOutputs(std::initializer_list<std::pair<const char*, std::string>> outputs);

// One frame for a command: prints the plan with --explain, opens the context, renders and
// prints the frame's warnings. The context stays alive with the frame (for GL info).
struct RenderedFrame {
    std::unique_ptr<GlContext> context;
    FrameResult frame;
};
Result<RenderedFrame> renderForCommand(const Scene& scene, const RenderOptions& render_options,
                                       const CommonOptions& options);

}  // namespace gbr::cli
