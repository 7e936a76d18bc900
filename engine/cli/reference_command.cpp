// gbr reference SCENE -o OUT.exr: the CPU double-precision reference render (SPEC 8).
#include "cli/cli_common.h"
#include "cli/subcommands.h"
#include "image/image.h"
#include "reference/reference_renderer.h"
#include "scene/shadow_mode.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iterator>

namespace gbr::cli {

namespace {

class ReferenceCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("reference", "render SCENE on the CPU in double precision (the accuracy yardstick) to an EXR");
        command_->add_option("SCENE", scene_path_, "scene file; omitted: the built-in showcase scene");
        command_->add_option("-o,--output", output_,
                             "output .exr: R G B A, the four lighting terms, object and primitive, and shadowed.X "
                             "when a light casts shadows (--layers chooses others)")
            ->capture_default_str();
        layers_option_ = command_->add_option(
            "--layers", layers_,
            "write, beside R G B A, the layers of SPEC 8 it computes exactly (alone or =all: every one); "
            "comma-separated: " + layerList());
        layers_option_->expected(0, 1);
        command_->add_option("--threads", threads_, "worker threads (0 = all cores)")->capture_default_str();
        command_->add_flag("--half", half_, "half-float colour channels");
        // The reference is exact unless asked otherwise (SPEC 8); set before the option is
        // declared so that --help shows this default.
        options_.cutoff = 0.0;
        addCommonOptions(*command_, options_, {.gl = false, .explain = false, .stats = false});
    }

    Result<void> execute() override {
        // Before anything else, so that a bad output path fails at once (docs/cli.md).
        if (auto ok = checkOutputs({{"-o", output_}}); !ok) return ok;
        const std::string ext = std::filesystem::path(output_).extension().string();
        if (ext != ".exr" && ext != ".EXR")
            return badInput(output_ + ": the reference writes EXR only (linear float)");
        if (auto ok = checkCutoff(options_.cutoff); !ok) return ok;
        if (threads_ < 0) return badInput("--threads: must be >= 0");
        auto wanted = wantedLayers();
        if (!wanted) return std::unexpected(wanted.error());
        auto scene = loadSceneForCommand(scene_path_, options_);
        if (!scene) return std::unexpected(scene.error());
        ReferenceOptions options;
        if (!wanted->empty()) {
            options.surface = options.terms = options.ids = options.shadowed = true;
        } else {
            options.shadowed = !shadowCastingLights(*scene).empty();
        }
        options.cutoff = options_.cutoff;
        options.threads = threads_;
        options.progress = !options_.quiet;
        options.samples = options_.samples;
        const auto start = std::chrono::steady_clock::now();
        auto image = renderReference(*scene, options);
        if (!image) return std::unexpected(image.error());
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!wanted->empty()) keepLayers(*image, *wanted);
        image->string_attributes["gbr.version"] = GBR_VERSION;
        std::size_t saturated = 0;
        for (const char* name : {"R", "G", "B"})
            if (const ImageChannel* c = image->find(name)) saturated += countSaturatedFloats(c->values);
        if (saturated > 0)
            printWarning(options_, std::to_string(saturated) + " radiance values overflowed 32-bit "
                                   "float and were saturated at its largest finite value");
        auto report = writeExrChannels(output_, *image, half_);
        if (!report) return std::unexpected(report.error());
        if (report->saturated_values > 0)
            printWarning(options_, output_ + ": " + std::to_string(report->saturated_values) +
                                       " values beyond the half-float range saturated");
        printNote(options_, "wrote " + output_ + " (" + std::to_string(image->width) + "x" +
                                std::to_string(image->height) + ", " + std::to_string(seconds) + " s)");
        return {};
    }

private:
    // The layers of SPEC 8 the reference computes exactly, by layer name.
    static constexpr const char* kLayers[] = {"N", "P", "Z", "ambient", "diffuse", "specular", "emission",
                                              "material", "object", "primitive", "shadowed"};
    static std::string layerList() {
        std::string out;
        for (const char* layer : kLayers) out += (out.empty() ? "" : ", ") + std::string(layer);
        return out;
    }
    static std::string layerOf(const std::string& channel) { return channel.substr(0, channel.find('.')); }

    // The layers --layers asks for: empty without it, every one for a bare --layers or "all".
    Result<std::vector<std::string>> wantedLayers() const {
        if (layers_option_->count() == 0) return std::vector<std::string>{};
        if (layers_.empty() || layers_ == "all") return std::vector<std::string>(std::begin(kLayers), std::end(kLayers));
        std::vector<std::string> wanted = splitCommas(layers_);
        for (const std::string& layer : wanted)
            if (std::find(std::begin(kLayers), std::end(kLayers), layer) == std::end(kLayers))
                return badInput("--layers: unknown layer '" + layer + "' (the reference computes " + layerList() +
                                "; R G B A are always written). A bare --layers before SCENE takes SCENE as its "
                                "list: write --layers=all, or SCENE first");
        if (wanted.empty()) return badInput("--layers: the list names no layer");
        return wanted;
    }

    // R G B A and the channels of the wanted layers, in the reference's order.
    static void keepLayers(ChannelImage& image, const std::vector<std::string>& wanted) {
        std::erase_if(image.channels, [&](const ImageChannel& c) {
            const std::string layer = layerOf(c.name);
            const bool rgba = c.name == "R" || c.name == "G" || c.name == "B" || c.name == "A";
            return !rgba && std::find(wanted.begin(), wanted.end(), layer) == wanted.end();
        });
    }

    std::string scene_path_;
    std::string layers_;
    CLI::Option* layers_option_ = nullptr;
    std::string output_ = "reference.exr";
    int threads_ = 0;
    bool half_ = false;
    CommonOptions options_;
};

}  // namespace

std::unique_ptr<Subcommand> makeReferenceCommand() { return std::make_unique<ReferenceCommand>(); }

}  // namespace gbr::cli
