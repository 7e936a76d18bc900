// gbr render / gbr dump --frames A:B[:STEP] (SPEC 13): one output file per frame of the scene's
// light animation, named from a pattern with a run of '#' for the frame number
// (docs/cli.md, "Frame sequences").
#pragma once

#include "cli/cli_common.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "util/error.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace gbr::cli {

// Frame numbers are 0..kMaxFrameNumber: t = k / fps stays exact to far below a frame, and a
// range of them is never more work than a user meant.
inline constexpr std::int64_t kMaxFrameNumber = 9'999'999;

// A:B[:STEP], or one frame A: frames A, A + STEP, ... up to B inclusive.
struct FrameRange {
    std::int64_t first = 0;
    std::int64_t last = 0;
    std::int64_t step = 1;
    std::int64_t count() const { return (last - first) / step + 1; }
};
// BadInput "--frames TEXT: ..." when it is not integers 0..kMaxFrameNumber with B >= A and STEP >= 1.
Result<FrameRange> parseFrameRange(const std::string& text);

// An output path with one run of '#' in its file name: `head` + the frame number zero-padded
// to `digits` + `tail`. A number wider than the run is written in full (12345 for ####), as
// printf's %04d, Blender and ffmpeg do.
struct FramePattern {
    std::string head;
    std::string tail;
    int digits = 0;
    std::string path(std::int64_t frame) const;
};
// BadInput naming `option` when `path` has no '#', several runs of them, or one outside the
// file name.
Result<FramePattern> parseFramePattern(const std::string& option, const std::string& path);

// --frames, --fps, --overwrite, as render and dump take them.
struct FrameOptions {
    std::string frames;  // "" = one still image
    double fps = 24.0;
    bool overwrite = false;
    bool active() const { return !frames.empty(); }
};
void addFrameOptions(CLI::App& command, FrameOptions& options);

// The seconds of frame k: k / fps (SPEC 13).
double frameTime(std::int64_t frame, double fps);

// What a sequence needs from the command that runs it.
struct FrameSequence {
    std::string label;                // "render", "dump": starts every progress line
    FramePattern pattern;
    FrameRange range;
    FrameOptions options;
    // Ok when the existing file at `path` is a complete output of this run (a whole image of
    // the frame's size); otherwise the reason it is not, and the frame is rendered again.
    std::function<Result<void>(const std::string& path)> complete;
    // Writes a rendered frame to `path` (atomically).
    std::function<Result<void>(const FrameResult& frame, const std::string& path)> write;
};

// Uploads the scene once (the context opens only when some frame needs rendering), then
// renders each frame of the range whose output is not already complete (all of them with
// --overwrite) with the lights where the animation puts them at frameTime(k) (the scene's
// lights as written when it has none: one warning). One line per frame on stderr unless
// --quiet: rendered, or skipped and why.
Result<void> renderFrameSequence(const Scene& scene, const RenderOptions& render_options,
                                 const CommonOptions& options, const FrameSequence& sequence);

// Checks the outputs of a render or dump before any work: without --frames, -o and --stats
// (checkOutputs), returning nullopt; with --frames, the range, the -o pattern (its folder
// checked as for one output) and --fps, refusing --stats (one frame's numbers), returning the
// sequence with its `complete` and `write` still to be set.
Result<std::optional<FrameSequence>> prepareOutputs(const std::string& label, const FrameOptions& frames,
                                                    const std::string& output, const CommonOptions& options);

}  // namespace gbr::cli
