// A frame's readback as channels (R, G, B, A, and object / primitive when the frame wrote
// ids): the form the error metrics of SPEC 8 compare (image/metrics.h), so a benchmark row
// can be measured against the reference without a file in between.
#pragma once

#include "image/image.h"
#include "passes/readback_pass.h"

namespace gbr {

ChannelImage frameChannels(const FrameReadback& frame);

}  // namespace gbr
