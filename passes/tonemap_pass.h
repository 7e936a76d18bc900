// Tonemap pass (gbr view's final image): the HDR radiance to 8-bit display values on the GPU,
// with the scene's exposure, tonemap operator and sRGB encoding exactly as the CPU encodes a
// PNG (shaders/common/display.glsl mirrors engine/image/tonemap.cpp), so that no frame is
// read back. Also shown in place of a debug view when the strategy has no G-buffer.
// Reads: hdr.radiance. Creates: display.color (RGBA8).
#pragma once

#include "frame/pass_graph.h"

namespace gbr {

struct FrameContext;

void addTonemapPass(PassGraph& graph, const FrameContext& frame);

}  // namespace gbr
