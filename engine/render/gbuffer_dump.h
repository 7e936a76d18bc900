// The channels of `gbr dump` (SPEC 7), decoded from what the frame read back: the G-buffer
// exactly as the lighting pass saw it, and the lighting terms the lighting pass wrote.
// Plain data: no GL.
#pragma once

#include "image/image.h"
#include "render/renderer.h"
#include "frame/view.h"
#include "util/error.h"

#include <string>
#include <vector>

namespace gbr {

// Layer names accepted by --layers, in file order: "RGBA" (R G B A), albedo, N, P, Z, ambient,
// diffuse, specular, emission, material, object, primitive, lights.
const std::vector<std::string>& dumpLayerNames();

// BadInput naming the first unknown layer, so a command can refuse before any GL work.
Result<void> validateDumpLayers(const std::vector<std::string>& layers);

// `layers` empty = all. Unknown names are BadInput. The frame must come from a dump render.
Result<ChannelImage> buildGBufferDump(const FrameResult& frame, const ViewSetup& view,
                                      const std::vector<std::string>& layers);

}  // namespace gbr
