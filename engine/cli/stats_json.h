// `--stats FILE.json` (SPEC 6): the run's timings and counters as data.
#pragma once

#include "render/renderer.h"
#include "util/error.h"

#include <string>

namespace gbr::cli {

Result<void> writeStatsJson(const std::string& path, const GlInfo& gl, const FrameResult& frame);

}  // namespace gbr::cli
