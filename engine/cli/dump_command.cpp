// gbr dump SCENE -o OUT.exr: every G-buffer layer and lighting term in one EXR (SPEC 7).
#include "cli/cli_common.h"
#include "cli/stats_json.h"
#include "cli/subcommands.h"
#include "image/image.h"
#include "render/gbuffer_dump.h"
#include "render/renderer.h"

#include <cstdio>
#include <filesystem>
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
    }

    Result<void> execute() override {
        // Before anything else, so that a bad output path fails at once (docs/cli.md).
        if (auto ok = checkOutputs({{"-o", output_}, {"--stats", options_.stats_path}}); !ok) return ok;
        const std::string ext = std::filesystem::path(output_).extension().string();
        if (ext != ".exr" && ext != ".EXR") return badInput(output_ + ": a dump is an EXR file");
        const std::vector<std::string> layers = splitCommas(layers_);
        if (auto ok = validateDumpLayers(layers); !ok) return ok;
        CommandProgress progress("dump", options_);
        progress.begin("loading the scene");
        auto scene = loadSceneForCommand(scene_path_, options_);
        if (!scene) return std::unexpected(scene.error());
        auto render_options = renderOptionsFrom(options_);
        if (!render_options) return std::unexpected(render_options.error());
        render_options->dump = true;
        auto rendered = renderForCommand(*scene, *render_options, options_, &progress);
        if (!rendered) return std::unexpected(rendered.error());
        const FrameResult* frame = &rendered->frame;
        progress.begin("writing " + output_);
        const ViewSetup view = makeViewSetup(scene->camera, scene->image.width, scene->image.height);
        auto image = buildGBufferDump(*frame, view, layers);
        if (!image) return std::unexpected(image.error());
        image->string_attributes["gbr.version"] = GBR_VERSION;
        image->string_attributes["gbr.scene"] = scene->source.empty() ? "(built-in showcase)" : scene->source;
        image->string_attributes["gbr.gbufferLayout"] = options_.gbuffer;
        image->string_attributes["gbr.lighting"] = strategyName(frame->plan.strategy);
        image->string_attributes["gbr.cutoff"] = std::to_string(render_options->cutoff);
        if (options_.samples > 1) image->string_attributes["gbr.samples"] = std::to_string(options_.samples);
        auto report = writeExrChannels(output_, *image, half_);
        if (!report) return std::unexpected(report.error());
        if (!report->clean())
            printWarning(options_, output_ + ": " + std::to_string(report->saturated_values) +
                                       " values beyond the half-float range saturated at 65504");
        if (!options_.stats_path.empty()) {
            auto ok = writeStatsJson(options_.stats_path, queryGlInfo(rendered->context->backendName()),
                                     *frame, options_.samples);
            if (!ok) return ok;
        }
        progress.finish();
        printNote(options_, "wrote " + output_ + " (" + std::to_string(image->channels.size()) + " channels)");
        return {};
    }

private:
    std::string scene_path_;
    std::string output_;
    std::string layers_;
    bool half_ = false;
    CommonOptions options_;
};

}  // namespace

std::unique_ptr<Subcommand> makeDumpCommand() { return std::make_unique<DumpCommand>(); }

}  // namespace gbr::cli
