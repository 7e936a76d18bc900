// Supersampling (`--samples N`, SPEC 1): the frame is rendered at N times the output size in
// each direction and box-filtered down. Output pixel (i, j) is then the mean of the N x N
// samples at (i + (a + 0.5) / N, j + (b + 0.5) / N), a, b = 0..N-1: the pixel centres of the
// large image, which are the positions the reference renderer traces with the same N
// (reference/reference_renderer.h), so accuracy stays comparable. N = 1 is the plain frame.
// Everything but renderSupersampled is plain data.
#pragma once

#include "render/renderer.h"
#include "scene/scene.h"
#include "util/error.h"

#include <functional>

namespace gbr {

// BadInput when `samples` is outside 1..kMaxSamples (scene.h) or the large image would exceed the side
// limit of SPEC 11 (the message gives the large size and what to change).
Result<void> checkSamples(int samples, int width, int height);

// The image of the large frame: `samples` x the size, and an outline `samples` x as wide so
// that it keeps its width in output pixels.
ImageSettings supersampledImage(const ImageSettings& image, int samples);

// Which of the N x N samples of a pixel stands for it where averaging means nothing (ids,
// material, normals, positions, depth, light counts): a = b = N / 2, the centre for odd N and
// the sample just right of and below it for even N.
inline int centreSample(int samples) { return samples / 2; }

// A frame rendered at `samples` x the output size, resolved to the output size. The radiance
// (RGB and coverage alpha) and the dump's four lighting terms are box-filtered, in linear
// float (accumulated in double, so saturated values stay finite); the ids and the dump's
// G-buffer layers (albedo, N, P, Z, material) and light counts come from the centre sample.
// covered_pixels counts output pixels with some coverage; the other counters, the plan and
// the timings stay those of the large frame (the work that was done).
FrameResult resolveSupersampled(FrameResult large, int samples);

// renderer.setScene(scene), one frame at `samples` x the size with the scene's camera and
// lights, resolved; `before_resolve` (if set) runs between the two (progress). With 1 sample
// this is renderer.render(scene, options).
Result<FrameResult> renderSupersampled(Renderer& renderer, const Scene& scene,
                                       const RenderOptions& options, int samples,
                                       const std::function<void()>& before_resolve = {});

// One frame of the scene already uploaded to `renderer` (Renderer::setScene), rendered at
// `samples` x input.image's size and resolved to it (`before_resolve` between the two): a
// frame of a sequence (gbr render --frames). With 1 sample this is renderer.renderFrame(input).
Result<FrameResult> renderFrameSupersampled(Renderer& renderer, FrameInput input,
                                            const RenderOptions& options, int samples,
                                            const std::function<void()>& before_resolve = {});

}  // namespace gbr
