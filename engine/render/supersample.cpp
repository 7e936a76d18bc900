#include "render/supersample.h"

#include <utility>

namespace gbr {
namespace {

// Four floats per pixel: the mean over each pixel's block, or its centre sample.
std::vector<float> boxFilter(const std::vector<float>& large, int width, int height, int n) {
    std::vector<float> out(std::size_t(width) * height * 4);
    const std::size_t large_width = std::size_t(width) * n;
    const double inv = 1.0 / double(n * n);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            double sum[4] = {0, 0, 0, 0};
            for (int b = 0; b < n; ++b) {
                const float* row = &large[((std::size_t(j) * n + b) * large_width + std::size_t(i) * n) * 4];
                for (int a = 0; a < n; ++a)
                    for (int c = 0; c < 4; ++c) sum[c] += row[a * 4 + c];
            }
            float* o = &out[(std::size_t(j) * width + i) * 4];
            for (int c = 0; c < 4; ++c) o[c] = float(sum[c] * inv);
        }
    return out;
}

std::vector<float> centre(const std::vector<float>& large, int width, int height, int n,
                          int components) {
    std::vector<float> out(std::size_t(width) * height * components);
    const std::size_t large_width = std::size_t(width) * n;
    const int k = centreSample(n);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const std::size_t from = (std::size_t(j) * n + k) * large_width + std::size_t(i) * n + k;
            const std::size_t to = std::size_t(j) * width + i;
            for (int c = 0; c < components; ++c)
                out[to * components + c] = large[from * components + c];
        }
    return out;
}

}  // namespace

Result<void> checkSamples(int samples, int width, int height) {
    if (samples < 1 || samples > kMaxSamples)
        return badInput("--samples " + std::to_string(samples) + ": must be in 1.." +
                        std::to_string(kMaxSamples));
    if (std::int64_t(width) * samples > kMaxImageSide || std::int64_t(height) * samples > kMaxImageSide)
        return badInput("--samples " + std::to_string(samples) + ": renders " + std::to_string(width) +
                        "x" + std::to_string(height) + " at " + std::to_string(std::int64_t(width) * samples) +
                        "x" + std::to_string(std::int64_t(height) * samples) +
                        ", beyond the side limit of " + std::to_string(kMaxImageSide) +
                        "; use fewer samples or a smaller --size");
    return {};
}

ImageSettings supersampledImage(const ImageSettings& image, int samples) {
    ImageSettings large = image;
    large.width = image.width * samples;
    large.height = image.height * samples;
    if (large.outline) large.outline->width_px *= samples;
    return large;
}

FrameResult resolveSupersampled(FrameResult large, int n) {
    if (n <= 1) return large;
    const int width = large.radiance.width / n, height = large.radiance.height / n;
    FrameResult out = std::move(large);
    const ImageRGBA big = std::move(out.radiance);
    out.radiance = ImageRGBA{width, height, boxFilter(big.pixels, width, height, n)};
    if (!out.object_ids.empty()) out.object_ids = centre(out.object_ids, width, height, n, 1);
    if (!out.primitive_ids.empty()) out.primitive_ids = centre(out.primitive_ids, width, height, n, 1);
    if (out.dump) {
        DumpBuffers& d = *out.dump;
        std::vector<std::vector<float>*> sampled = {&d.world_position, &d.world_normal, &d.albedo};
        for (const DumpTerm& t : kDumpTerms) {
            std::vector<float>& values = d.*t.values;
            if (!t.colour) sampled.push_back(&values);
            else if (!values.empty()) values = boxFilter(values, width, height, n);
        }
        for (std::vector<float>* s : sampled)
            if (!s->empty()) *s = centre(*s, width, height, n, int(s->size() / (std::size_t(width) * height * n * n)));
    }
    out.covered_pixels = 0;
    for (std::size_t p = 3; p < out.radiance.pixels.size(); p += 4) out.covered_pixels += out.radiance.pixels[p] > 0.0f;
    return out;
}

Result<FrameResult> renderFrameSupersampled(Renderer& renderer, FrameInput input,
                                            const RenderOptions& options, int samples,
                                            const std::function<void()>& before_resolve) {
    if (samples <= 1) return renderer.renderFrame(input, options);
    if (auto ok = checkSamples(samples, input.image.width, input.image.height); !ok)
        return std::unexpected(ok.error());
    input.image = supersampledImage(input.image, samples);
    auto frame = renderer.renderFrame(input, options);
    if (!frame) return frame;
    if (before_resolve) before_resolve();
    return resolveSupersampled(std::move(*frame), samples);
}

Result<FrameResult> renderSupersampled(Renderer& renderer, const Scene& scene,
                                       const RenderOptions& options, int samples,
                                       const std::function<void()>& before_resolve) {
    if (samples <= 1) return renderer.render(scene, options);
    if (auto ok = checkSamples(samples, scene.image.width, scene.image.height); !ok)
        return std::unexpected(ok.error());
    if (auto ok = renderer.setScene(scene); !ok) return std::unexpected(ok.error());
    auto frame = renderFrameSupersampled(renderer, frameInputOf(scene), options, samples, before_resolve);
    if (frame) frame->upload_ms = renderer.lastUploadMs();
    return frame;
}

}  // namespace gbr
