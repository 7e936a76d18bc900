// gbr diff A B: the error metrics of SPEC 8 between two images (EXR or PNG); exit 1 when a
// threshold is exceeded.
#include "cli/cli_common.h"
#include "cli/subcommands.h"
#include "image/image.h"
#include "image/metrics.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace gbr::cli {

namespace {

// EXR files keep every channel (object/primitive separate coverage from shading error);
// PNGs become R, G, B, A.
Result<ChannelImage> loadChannels(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".exr" || ext == ".EXR") return readExrChannels(path);
    auto rgba = readImage(path);
    if (!rgba) return std::unexpected(rgba.error());
    ChannelImage image;
    image.width = rgba->width;
    image.height = rgba->height;
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
        ImageChannel channel{names[c], {}};
        channel.values.reserve(std::size_t(rgba->width) * rgba->height);
        for (std::size_t i = c; i < rgba->pixels.size(); i += 4) channel.values.push_back(rgba->pixels[i]);
        image.channels.push_back(std::move(channel));
    }
    return image;
}

class DiffCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("diff", "compare two images (EXR or PNG; B is the reference) and print the error metrics");
        command_->add_option("A", a_, "image under test")->required();
        command_->add_option("B", b_, "reference image")->required();
        command_->add_option("--max-abs", max_abs_, "exit 1 when the max absolute error exceeds X");
        command_->add_option("--min-psnr", min_psnr_, "exit 1 when the PSNR (dB) is below Y");
        command_->add_flag("--json", json_, "print the metrics as JSON");
        command_->add_flag("-q,--quiet", quiet_, "print nothing; only the exit status tells");
    }

    int run() override {
        for (const auto& [name, value] : {std::pair{"--max-abs", max_abs_}, std::pair{"--min-psnr", min_psnr_}})
            if (value && std::isnan(*value)) return report(Error{ExitCode::BadInput, std::string(name) + ": must be a number, got nan"});
        auto a = loadChannels(a_);
        if (!a) return report(a.error());
        auto b = loadChannels(b_);
        if (!b) return report(b.error());
        auto metrics = compareImages(*a, *b);
        if (!metrics) {
            Error e = metrics.error();
            e.message = "A = " + a_ + ", B = " + b_ + ": " + e.message;
            return report(e);
        }
        if (!quiet_) {
            if (json_) {
                std::printf("%s\n", metricsToJson(*metrics).c_str());
            } else {
                std::printf("A: %s\nB: %s\n%s", a_.c_str(), b_.c_str(), formatMetrics(*metrics).c_str());
            }
        }
        return exceedsThresholds(*metrics, max_abs_, min_psnr_) ? 1 : 0;
    }

private:
    static int report(const Error& e) {
        printError(e);
        return exitCode(e);
    }
    std::string a_, b_;
    std::optional<double> max_abs_, min_psnr_;
    bool json_ = false;
    bool quiet_ = false;
};

}  // namespace

std::unique_ptr<Subcommand> makeDiffCommand() { return std::make_unique<DiffCommand>(); }

}  // namespace gbr::cli
