// Readback (the frame's explicit output to the CPU): the linear HDR radiance, and for dumps
// and coverage comparisons the decoded G-buffer, the lighting terms and the ids, rows
// flipped to top-down. A side-effect pass: it runs although no pass reads what it makes.
// The viewer presents on the GPU instead and has no readback (passes/present_pass.h).
#pragma once

#include "frame/pass_graph.h"
#include "image/image.h"

#include <iterator>
#include <optional>
#include <string_view>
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

// The lighting terms of a dump, listed once, in the layer order of hdr.terms (the order the
// shaders write them under GBR_WRITE_TERMS): the --layers name, where the readback puts the
// layer, and whether it is a colour (R, G, B, averaged when supersampled) or the light count
// (one channel, taken at one sample).
struct DumpTerm {
    const char* layer;
    std::vector<float> DumpBuffers::*values;
    bool colour;
};
inline constexpr DumpTerm kDumpTerms[] = {
    {"ambient", &DumpBuffers::ambient, true},   {"diffuse", &DumpBuffers::diffuse, true},
    {"specular", &DumpBuffers::specular, true}, {"emission", &DumpBuffers::emission, true},
    {"lights", &DumpBuffers::light_count, false},
};

// The layer of hdr.terms that holds the term named `layer`; -1 for none.
constexpr int dumpTermLayer(std::string_view layer) {
    for (int i = 0; i < int(std::size(kDumpTerms)); ++i)
        if (kDumpTerms[i].layer == layer) return i;
    return -1;
}

struct FrameReadback {
    ImageRGBA radiance;  // linear, top-down; A = 1 on surfaces, 0 on background
    // With RenderOptions::display and capture: the presented 8-bit pixels (present pass).
    ImageRGBA8 display;
    // object and primitive ids of the visible opaque surface (-1 = background), when asked.
    std::vector<float> object_ids;
    std::vector<float> primitive_ids;
    std::optional<DumpBuffers> dump;  // with RenderOptions::dump
};

// The pass writes the images into `out` (and nothing else).
void addReadbackPass(PassGraph& graph, const FrameContext& frame, FrameReadback& out);

}  // namespace gbr
