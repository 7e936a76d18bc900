// `--stats FILE.json` (SPEC 6): the run's timings and counters as data.
#pragma once

#include "render/renderer.h"
#include "util/error.h"

#include <string>

namespace gbr::cli {

// `samples`: --samples N; "image" is the output size, the counters are the frame's, which was
// rendered at N x that size.
Result<void> writeStatsJson(const std::string& path, const GlInfo& gl, const FrameResult& frame,
                            int samples = 1);

}  // namespace gbr::cli
