// gbr dump SCENE -o OUT.exr: every G-buffer layer and lighting term in one EXR (SPEC 7).
#include "cli/cli_common.h"
#include "cli/frame_sequence.h"
#include "cli/stats_json.h"
#include "cli/subcommands.h"
#include "image/image.h"
#include "render/gbuffer_dump.h"
#include "render/renderer.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

namespace gbr::cli {

namespace {

class DumpCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("dump", "render SCENE and write every G-buffer layer and lighting term into one EXR");
        command_->add_option("SCENE", scene_path_, "scene file; omitted: the built-in showcase scene");
        command_->add_option("-o,--output", output_, "output .exr")->required();
        command_->add_flag("--half", half_, "half floats (Z, P, ids and counts stay float)");
        command_->add_option("--layers", layers_, "comma-separated subset of: RGBA, albedo, N, P, Z, ambient, "
                                                  "diffuse, specular, emission, material, object, primitive, lights");
        addCommonOptions(*command_, options_, {.forward = false});
        addFrameOptions(*command_, frames_);
    }

    Result<void> execute() override {
        // Before anything else, so that a bad output path fails at once (docs/cli.md).
        auto prepared = prepareOutputs("dump", frames_, output_, options_);
        if (!prepared) return std::unexpected(prepared.error());
        std::optional<FrameSequence> sequence = std::move(*prepared);
        const std::string ext = std::filesystem::path(output_).extension().string();
        if (ext != ".exr" && ext != ".EXR") return badInput(output_ + ": a dump is an EXR file");
        layers_list_ = splitCommas(layers_);
        if (auto ok = validateDumpLayers(layers_list_); !ok) return ok;
        std::optional<CommandProgress> progress;  // a sequence prints a line per frame instead
        if (!sequence) progress.emplace("dump", options_).begin("loading the scene");
        auto scene = loadSceneForCommand(scene_path_, options_);
        if (!scene) return std::unexpected(scene.error());
        auto render_options = renderOptionsFrom(options_);
        if (!render_options) return std::unexpected(render_options.error());
        render_options->dump = true;
        if (sequence) {
            const int width = scene->image.width, height = scene->image.height;
            // A dump exists complete when it reads back whole, every channel, at the frame's size.
            sequence->complete = [width, height](const std::string& path) -> Result<void> {
                auto image = readExrChannels(path);
                if (!image) return std::unexpected(image.error());
                if (image->width != width || image->height != height || image->channels.empty())
                    return badInput(path + ": is not a " + std::to_string(width) + "x" + std::to_string(height) +
                                    " dump");
                return {};
            };
            sequence->write = [&](const FrameResult& frame, const std::string& path) -> Result<void> {
                auto written = writeDump(path, *scene, *render_options, frame);
                if (!written) return std::unexpected(written.error());
                return {};
            };
            return renderFrameSequence(*scene, *render_options, options_, *sequence);
        }
        auto rendered = renderForCommand(*scene, *render_options, options_, &*progress);
        if (!rendered) return std::unexpected(rendered.error());
        const FrameResult* frame = &rendered->frame;
        progress->begin("writing " + output_);
        auto channels = writeDump(output_, *scene, *render_options, *frame);
        if (!channels) return std::unexpected(channels.error());
        if (!options_.stats_path.empty()) {
            auto ok = writeStatsJson(options_.stats_path, queryGlInfo(rendered->context->backendName()),
                                     *frame, options_.samples);
            if (!ok) return ok;
        }
        progress->finish();
        printNote(options_, "wrote " + output_ + " (" + std::to_string(*channels) + " channels)");
        return {};
    }

    // The frame's dump channels with their header attributes, written atomically; returns the
    // channel count.
    Result<std::size_t> writeDump(const std::string& path, const Scene& scene, const RenderOptions& render_options,
                                  const FrameResult& frame) const {
        const ViewSetup view = makeViewSetup(scene.camera, scene.image.width, scene.image.height);
        auto image = buildGBufferDump(frame, view, layers_list_);
        if (!image) return std::unexpected(image.error());
        image->string_attributes["gbr.version"] = GBR_VERSION;
        image->string_attributes["gbr.scene"] = scene.source.empty() ? "(built-in showcase)" : scene.source;
        image->string_attributes["gbr.gbufferLayout"] = options_.gbuffer;
        image->string_attributes["gbr.lighting"] = strategyName(frame.plan.strategy);
        image->string_attributes["gbr.cutoff"] = std::to_string(render_options.cutoff);
        if (options_.samples > 1) image->string_attributes["gbr.samples"] = std::to_string(options_.samples);
        auto report = writeExrChannels(path, *image, half_);
        if (!report) return std::unexpected(report.error());
        if (!report->clean())
            printWarning(options_, path + ": " + std::to_string(report->saturated_values) +
                                       " values beyond the half-float range saturated at 65504");
        return image->channels.size();
    }

private:
    std::string scene_path_;
    std::string output_;
    std::string layers_;
    std::vector<std::string> layers_list_;  // layers_, split
    bool half_ = false;
    CommonOptions options_;
    FrameOptions frames_;
};

}  // namespace

std::unique_ptr<Subcommand> makeDumpCommand() { return std::make_unique<DumpCommand>(); }

}  // namespace gbr::cli
