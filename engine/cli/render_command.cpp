// gbr render SCENE [-o OUT]: scene file (or the built-in showcase) to PNG or EXR; with
// --frames, one file per frame of the scene's animation (cli/frame_sequence.h).
#include "cli/cli_common.h"
#include "cli/frame_sequence.h"
#include "cli/stats_json.h"
#include "cli/subcommands.h"
#include "image/image.h"
#include "render/renderer.h"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace gbr::cli {

namespace {

enum class OutputKind { Png, Exr };

Result<OutputKind> outputKind(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".png" || ext == ".PNG") return OutputKind::Png;
    if (ext == ".exr" || ext == ".EXR") return OutputKind::Exr;
    return badInput(path + ": unknown output type '" + ext + "' (expected .png or .exr)");
}

// A frame's output exists complete when it reads back as an image of the frame's size.
Result<void> checkCompleteImage(const std::string& path, int width, int height) {
    auto image = readImage(path);
    if (!image) return std::unexpected(image.error());
    if (image->width != width || image->height != height)
        return badInput(path + ": is " + std::to_string(image->width) + "x" + std::to_string(image->height) +
                        ", not the frame's " + std::to_string(width) + "x" + std::to_string(height));
    return {};
}

class RenderCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("render", "render SCENE (scene JSON, .gltf or .glb; none: the built-in showcase) to an image");
        command_->add_option("SCENE", scene_path_, "scene file; omitted: the built-in showcase scene");
        command_->add_option("-o,--output", output_, ".png (tonemapped 8-bit sRGB) or .exr (linear float RGBA)")
            ->capture_default_str();
        command_->add_flag("--half", half_, "EXR output in half floats");
        addCommonOptions(*command_, options_, {.exposure = true});
        addFrameOptions(*command_, frames_);
    }

    Result<void> execute() override {
        // Before anything else, so that a bad output path fails at once (docs/cli.md).
        auto prepared = prepareOutputs("render", frames_, output_, options_);
        if (!prepared) return std::unexpected(prepared.error());
        std::optional<FrameSequence> sequence = std::move(*prepared);
        auto kind = outputKind(output_);
        if (!kind) return std::unexpected(kind.error());
        auto exposure = exposureChoice(options_);
        if (!exposure) return std::unexpected(exposure.error());
        if (*kind == OutputKind::Exr && !options_.exposure.empty())
            printWarning(options_, "--exposure " + options_.exposure + ": " + output_ +
                                       " is an EXR, which holds the linear radiance unscaled; the exposure "
                                       "applies to PNG outputs and the viewer");
        if (sequence) {
            auto scene = loadSceneForCommand(scene_path_, options_);
            if (!scene) return std::unexpected(scene.error());
            auto render_options = renderOptionsFrom(options_);
            if (!render_options) return std::unexpected(render_options.error());
            const int width = scene->image.width, height = scene->image.height;
            sequence->complete = [width, height](const std::string& path) {
                return checkCompleteImage(path, width, height);
            };
            sequence->write = [&](const FrameResult& frame, const std::string& path) {
                return writeImage(*kind, path, *scene, frame, *exposure);
            };
            return renderFrameSequence(*scene, *render_options, options_, *sequence);
        }
        CommandProgress progress("render", options_);
        progress.begin("loading the scene");
        auto scene = loadSceneForCommand(scene_path_, options_);
        if (!scene) return std::unexpected(scene.error());
        auto render_options = renderOptionsFrom(options_);
        if (!render_options) return std::unexpected(render_options.error());
        auto rendered = renderForCommand(*scene, *render_options, options_, &progress);
        if (!rendered) return std::unexpected(rendered.error());
        const FrameResult* frame = &rendered->frame;

        progress.begin("writing " + output_);
        // Stats first: should they fail, the image output is still untouched (SPEC 1).
        if (!options_.stats_path.empty()) {
            auto ok = writeStatsJson(options_.stats_path, queryGlInfo(rendered->context->backendName()),
                                     *frame, options_.samples);
            if (!ok) return ok;
        }
        if (auto ok = writeImage(*kind, output_, *scene, *frame, *exposure); !ok) return ok;
        progress.finish();
        printNote(options_, "wrote " + output_ + " (" + std::to_string(frame->radiance.width) + "x" +
                                std::to_string(frame->radiance.height) + ", " +
                                std::to_string(frame->total_ms) + " ms)");
        return {};
    }

    // The frame's radiance as a tonemapped PNG or a linear EXR (atomically), with the warnings
    // of what the file cannot hold.
    Result<void> writeImage(OutputKind kind, const std::string& path, const Scene& scene, const FrameResult& frame,
                            const ExposureChoice& exposure) const {
        if (kind == OutputKind::Png) {
            ImageSettings image = scene.image;
            if (exposure.automatic) applyAutoExposure(frame.radiance, image, options_);
            else warnIfPhotometricClips(scene, frame.radiance, options_);
            return writePng(path, frame.radiance, {image.tonemap, image.exposure});
        }
        auto report = writeExr(path, frame.radiance, half_);
        if (!report) return std::unexpected(report.error());
        if (report->saturated_values > 0)
            printWarning(options_, path + ": " + std::to_string(report->saturated_values) +
                                       " values beyond the half-float range saturated at 65504");
        return {};
    }

private:
    std::string scene_path_;
    std::string output_ = "render.png";
    bool half_ = false;
    CommonOptions options_;
    FrameOptions frames_;
};

}  // namespace

std::unique_ptr<Subcommand> makeRenderCommand() { return std::make_unique<RenderCommand>(); }

}  // namespace gbr::cli
