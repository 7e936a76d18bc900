// gbr diff A B: the error metrics of SPEC 8 between two images (EXR or PNG); exit 1 when a
// threshold is exceeded, with a last line that says which (docs/cli.md).
#include "cli/cli_common.h"
#include "cli/subcommands.h"
#include "image/image.h"
#include "image/metrics.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

// What a file holds, from its first bytes (as readImage decides): an 8-bit PNG holds
// tonemapped, sRGB-encoded display values, an EXR linear radiance.
enum class ImageKind { Png, Exr, Other };

ImageKind imageKind(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[4] = {};
    in.read(head, sizeof head);
    if (in.gcount() < 4) return ImageKind::Other;
    if (head[0] == '\x89' && head[1] == 'P' && head[2] == 'N' && head[3] == 'G') return ImageKind::Png;
    if (head[0] == '\x76' && head[1] == '\x2f' && head[2] == '\x31' && head[3] == '\x01') return ImageKind::Exr;
    return ImageKind::Other;
}

Tonemap tonemapFromName(const std::string& name) {
    if (name == "reinhard") return Tonemap::Reinhard;
    if (name == "aces") return Tonemap::Aces;
    return Tonemap::Clamp;
}

class DiffCommand final : public Subcommand {
public:
    void attach(CLI::App& app) override {
        command_ = app.add_subcommand("diff", "compare two images (EXR or PNG; B is the reference) and print the error metrics");
        command_->add_option("A", a_, "image under test")->required();
        command_->add_option("B", b_, "reference image")->required();
        command_->add_option("--max-abs", max_abs_, "exit 1 when the max absolute error exceeds X");
        command_->add_option("--min-psnr", min_psnr_, "exit 1 when the PSNR (dB) is below Y");
        command_->add_option("--tonemap", tonemap_, "tonemap of both images before the 8-bit PSNR and the over-1/255 count: clamp, reinhard, aces")
            ->check(CLI::IsMember({"clamp", "reinhard", "aces"}))
            ->capture_default_str();
        command_->add_option("--exposure", exposure_, "exposure multiplier applied before that tonemap (> 0)")
            ->capture_default_str();
        command_->add_option("--shadow-band", shadow_band_, "with shadowed.X in both files: the edge band's radius in pixels around B's shadow boundaries (0..256)")
            ->capture_default_str();
        command_->add_flag("--json", json_, "print the metrics (and the threshold checks) as JSON");
        command_->add_flag("-q,--quiet", quiet_, "print nothing; only the exit status tells");
    }

    int run() override {
        for (const auto& [name, value] : {std::pair{"--max-abs", max_abs_}, std::pair{"--min-psnr", min_psnr_}})
            if (value && std::isnan(*value)) return report(Error{ExitCode::BadInput, std::string(name) + ": must be a number, got nan"});
        if (!std::isfinite(exposure_) || !(exposure_ > 0.0)) {
            char got[32];
            std::snprintf(got, sizeof got, "%g", exposure_);
            return report(Error{ExitCode::BadInput, std::string("--exposure: must be a finite number > 0, got ") + got});
        }
        if (!std::isfinite(shadow_band_) || shadow_band_ < 0.0 || shadow_band_ > 256.0) {
            char got[32];
            std::snprintf(got, sizeof got, "%g", shadow_band_);
            return report(Error{ExitCode::BadInput, std::string("--shadow-band: must be a number of pixels in 0..256, got ") + got});
        }
        auto a = loadChannels(a_);
        if (!a) return report(a.error());
        auto b = loadChannels(b_);
        if (!b) return report(b.error());
        MetricsOptions options;
        options.tonemap = {tonemapFromName(tonemap_), exposure_};
        options.label_a = a_;
        options.label_b = b_;
        options.shadow_band_px = shadow_band_;
        // The messages name the files themselves; the warning about what the numbers measure
        // only once there are numbers.
        auto metrics = compareImages(*a, *b, options);
        if (!metrics) return report(metrics.error());
        warnOnMixedKinds();
        const std::vector<ThresholdCheck> checks = checkThresholds(*metrics, max_abs_, min_psnr_);
        bool passed = true;
        for (const ThresholdCheck& c : checks) passed &= c.passed;
        if (!quiet_) {
            if (json_) {
                std::printf("%s\n", metricsToJson(*metrics, checks).c_str());
            } else {
                std::printf("A: %s\nB: %s\n%s", a_.c_str(), b_.c_str(), formatMetrics(*metrics).c_str());
                // The verdict comes last, so `tail -1` of a script's log says why it failed.
                if (!checks.empty()) std::printf("%s\n", formatVerdict(checks).c_str());
            }
        }
        return passed ? 0 : 1;
    }

private:
    // A PNG holds display values (tonemapped, 8-bit, sRGB), decoded to linear on reading; an
    // EXR holds linear radiance, often above 1. Their difference is mostly the tonemap and the
    // quantisation, not the renderer, so say so.
    void warnOnMixedKinds() const {
        const ImageKind ka = imageKind(a_), kb = imageKind(b_);
        if (quiet_ || ka == kb || ka == ImageKind::Other || kb == ImageKind::Other) return;
        const std::string& png = ka == ImageKind::Png ? a_ : b_;
        const std::string& exr = ka == ImageKind::Png ? b_ : a_;
        std::fprintf(stderr,
                     "gbr: warning: %s is an 8-bit PNG (tonemapped display values) and %s a linear "
                     "EXR: the errors measure the tonemap and the 8-bit rounding as well; compare "
                     "EXR with EXR, or PNG with PNG\n",
                     png.c_str(), exr.c_str());
    }

    static int report(const Error& e) {
        printError(e);
        return exitCode(e);
    }
    std::string a_, b_;
    std::optional<double> max_abs_, min_psnr_;
    std::string tonemap_ = "clamp";
    double exposure_ = 1.0;
    double shadow_band_ = 1.5;
    bool json_ = false;
    bool quiet_ = false;
};

}  // namespace

std::unique_ptr<Subcommand> makeDiffCommand() { return std::make_unique<DiffCommand>(); }

}  // namespace gbr::cli
