// Readback (the frame's explicit output to the CPU): the linear HDR radiance, and for dumps
// and coverage comparisons the decoded G-buffer, the lighting terms and the ids, rows
// flipped to top-down. A side-effect pass: it runs although no pass reads what it makes.
// The viewer presents on the GPU instead and has no readback (passes/present_pass.h).
#pragma once

#include "frame/pass_graph.h"
#include "image/image.h"

#include <optional>
#include <vector>

namespace gbr {

struct FrameContext;

// Everything `gbr dump` reads back besides the radiance, top-down, 4 floats per pixel,
// already decoded by the decode pass (world space; no encoding is known on the CPU).
struct DumpBuffers {
    std::vector<float> world_position;  // xyz world P, w = distance along the view axis (+inf: background)
    std::vector<float> world_normal;    // xyz world unit N, w = material index (-1: background)
    std::vector<float> albedo;          // rgb C_dif, a = 1 on surfaces, 0 on background
    std::vector<float> ambient, diffuse, specular, emission, light_count;
};

struct FrameReadback {
    ImageRGBA radiance;  // linear, top-down; A = 1 on surfaces, 0 on background
    // With RenderOptions::display and capture: the presented 8-bit pixels (present pass).
    ImageRGBA8 display;
    // object and primitive ids of the visible opaque surface (-1 = background), when asked.
    std::vector<float> object_ids;
    std::vector<float> primitive_ids;
    std::optional<DumpBuffers> dump;  // with RenderOptions::dump
    // Strategy forward: fragments that ran the lighting shader (an occlusion query over the
    // forward-opaque pass), overdraw included.
    std::uint64_t forward_fragments = 0;
};

void addReadbackPass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
