#include "cli/frame_sequence.h"

#include "lighting/light_animation.h"
#include "render/supersample.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <vector>

namespace gbr::cli {

namespace {

// A whole decimal number 0..kMaxFrameNumber, nothing else ("+1", "1.0", " 1" are refused).
std::optional<std::int64_t> frameNumber(std::string_view text) {
    std::int64_t value = -1;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    if (value < 0 || value > kMaxFrameNumber) return std::nullopt;
    return value;
}

std::vector<std::string_view> splitColons(std::string_view text) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (std::size_t colon; (colon = text.find(':', start)) != std::string_view::npos; start = colon + 1)
        parts.push_back(text.substr(start, colon - start));
    parts.push_back(text.substr(start));
    return parts;
}

std::string milliseconds(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f ms", ms);
    return text;
}

// One line per frame, on stderr unless --quiet, whether or not stderr is a terminal: a
// cluster task's log is where a user looks for which frames it did.
void printFrameLine(const CommonOptions& options, const FrameSequence& sequence, std::int64_t frame,
                    std::int64_t index, const std::string& what) {
    if (options.quiet) return;
    std::fprintf(stderr, "gbr: %s: frame %lld (%lld of %lld): %s\n", sequence.label.c_str(), (long long)frame,
                 (long long)index + 1, (long long)sequence.range.count(), what.c_str());
}

}  // namespace

Result<FrameRange> parseFrameRange(const std::string& text) {
    const auto problem = [&](const std::string& what) {
        return badInput("--frames " + text + ": " + what);
    };
    const std::vector<std::string_view> parts = splitColons(text);
    if (parts.size() > 3) return problem("expected A:B or A:B:STEP (or one frame A)");
    std::int64_t numbers[3] = {0, 0, 1};
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const auto number = frameNumber(parts[i]);
        if (!number)
            return problem("'" + std::string(parts[i]) + "' is not a whole number in 0.." +
                           std::to_string(kMaxFrameNumber) + " (expected A:B or A:B:STEP)");
        numbers[i] = *number;
    }
    FrameRange range{numbers[0], parts.size() == 1 ? numbers[0] : numbers[1], numbers[2]};
    if (range.last < range.first)
        return problem("the last frame " + std::to_string(range.last) + " comes before the first " +
                       std::to_string(range.first) + " (A:B needs B >= A)");
    if (range.step < 1) return problem("STEP must be at least 1");
    return range;
}

std::string FramePattern::path(std::int64_t frame) const {
    std::string number = std::to_string(frame);
    if (int(number.size()) < digits) number.insert(0, std::size_t(digits) - number.size(), '0');
    return head + number + tail;
}

Result<FramePattern> parseFramePattern(const std::string& option, const std::string& path) {
    const std::size_t name_start = path.find_last_of('/') + 1;  // 0 when there is no folder
    const std::size_t first = path.find('#');
    const auto problem = [&](const std::string& what) {
        return badInput(option + " " + path + ": " + what);
    };
    if (first == std::string::npos)
        return problem("--frames needs an output pattern with a run of # for the frame number, such as "
                       "out.####.png");
    if (first < name_start) return problem("the # of the frame number must be in the file name, not in a folder");
    const std::size_t end = path.find_first_not_of('#', first);
    if (end != std::string::npos && path.find('#', end) != std::string::npos)
        return problem("more than one run of #: the frame number needs exactly one, such as out.####.png");
    FramePattern pattern;
    pattern.head = path.substr(0, first);
    pattern.tail = end == std::string::npos ? "" : path.substr(end);
    pattern.digits = int((end == std::string::npos ? path.size() : end) - first);
    return pattern;
}

void addFrameOptions(CLI::App& command, FrameOptions& options) {
    CLI::Option* frames = command.add_option("--frames", options.frames,
                       "A:B[:STEP]: render frames A..B (inclusive, every STEP-th; or one frame A) of the scene's "
                       "light animation, one file each: -o names them with a run of # for the zero-padded "
                       "frame number (out.####.png); an output already complete is skipped");
    // Without --frames they would mean nothing: refused (exit 2) rather than silently ignored.
    command.add_option("--fps", options.fps, "with --frames: frames per second; frame k shows time k / fps")
        ->capture_default_str()
        ->needs(frames);
    command.add_flag("--overwrite", options.overwrite,
                     "with --frames: render every frame again, even where its output is complete")
        ->needs(frames);
}

double frameTime(std::int64_t frame, double fps) { return double(frame) / fps; }

Result<std::optional<FrameSequence>> prepareOutputs(const std::string& label, const FrameOptions& frames,
                                                    const std::string& output, const CommonOptions& options) {
    if (!frames.active()) {
        if (auto ok = checkOutputs({{"-o", output}, {"--stats", options.stats_path}}); !ok)
            return std::unexpected(ok.error());
        return std::nullopt;
    }
    FrameSequence sequence;
    sequence.label = label;
    sequence.options = frames;
    auto range = parseFrameRange(frames.frames);
    if (!range) return std::unexpected(range.error());
    sequence.range = *range;
    auto pattern = parseFramePattern("-o", output);
    if (!pattern) return std::unexpected(pattern.error());
    sequence.pattern = *pattern;
    if (!(frames.fps > 0.0) || !std::isfinite(frames.fps) || frames.fps > 1e6)
        return badInput("--fps: must be a number in (0, 1e6], got " + std::to_string(frames.fps));
    if (!options.stats_path.empty())
        return badInput("--stats: not with --frames (it holds one frame's timings); render the frame alone "
                        "with --stats");
    // The folder of the outputs is checked at once, as for a single output (docs/cli.md).
    if (auto ok = checkOutputs({{"-o", sequence.pattern.path(sequence.range.first)}}); !ok)
        return std::unexpected(ok.error());
    return sequence;
}

Result<void> renderFrameSequence(const Scene& scene, const RenderOptions& render_options,
                                 const CommonOptions& options, const FrameSequence& sequence) {
    if (options.explain) {  // the plan of the scene as written; each frame's may differ as lights move
        auto plan = Renderer::plan(scene, render_options);
        if (!plan) return std::unexpected(plan.error());
        std::fputs(plan->explain().c_str(), stdout);
    }
    if (!scene.light_orbits)
        printWarning(options, (scene.source.empty() ? std::string("the scene") : scene.source) +
                                  ": no animation.light_orbits: every frame is the same image");
    // The GL context and the scene upload come with the first frame that needs rendering, so
    // a rerun over finished frames opens nothing.
    std::unique_ptr<GlContext> context;
    std::unique_ptr<Renderer> renderer;
    std::vector<Light> moving;
    std::set<std::string> warned;  // each plan warning once for the run, not once per frame
    std::int64_t rendered = 0, skipped = 0;
    for (std::int64_t index = 0; index < sequence.range.count(); ++index) {
        const std::int64_t frame = sequence.range.first + index * sequence.range.step;
        const std::string path = sequence.pattern.path(frame);
        std::error_code ec;
        if (!sequence.options.overwrite && std::filesystem::exists(path, ec)) {
            auto complete = sequence.complete(path);
            if (complete) {
                printFrameLine(options, sequence, frame, index,
                               path + " is already complete, skipped (--overwrite renders it again)");
                ++skipped;
                continue;
            }
            printWarning(options, complete.error().message + ": rendering frame " + std::to_string(frame) +
                                      " again");
        }
        if (!renderer) {
            auto opened = openContext(options);
            if (!opened) return std::unexpected(opened.error());
            context = std::move(*opened);
            renderer = std::make_unique<Renderer>();
            if (auto ok = renderer->setScene(scene); !ok) return ok;
            printNote(options, "scene uploaded in " + milliseconds(renderer->lastUploadMs()));
        }
        FrameInput input = frameInputOf(scene);
        if (scene.light_orbits) {
            animateLights(scene.lights, *scene.light_orbits, frameTime(frame, sequence.options.fps), moving);
            input.lights = moving;
        }
        auto result = renderFrameSupersampled(*renderer, input, render_options, options.samples);
        if (!result) return std::unexpected(result.error());
        for (const std::string& w : result->plan.warnings)
            if (warned.insert(w).second) printWarning(options, w);
        if (auto ok = sequence.write(*result, path); !ok) return ok;
        printFrameLine(options, sequence, frame, index, "wrote " + path + " (" + milliseconds(result->total_ms) + ")");
        ++rendered;
    }
    printNote(options, std::to_string(rendered) + " frames rendered, " + std::to_string(skipped) + " skipped");
    return {};
}

}  // namespace gbr::cli
