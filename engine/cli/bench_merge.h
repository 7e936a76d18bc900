// gbr bench --merge DIR... (SPEC 13): the shards of one sweep (gbr bench --shard K/N, each
// with its own --out) joined into one bench.json, bench.csv and plots, as one run would have
// written them. Refused (BadInput, exit 2) with the file and the row or option named: a folder
// without bench.json, a bench.json that is not a shard's, shards of different sweeps (scene
// or options), a shard given twice, a row in two shards, a row in none.
#pragma once

#include "cli/cli_common.h"
#include "util/error.h"

#include <string>
#include <vector>

namespace gbr::cli {

Result<void> mergeBenchShards(const std::vector<std::string>& dirs, const std::string& out_dir,
                              const CommonOptions& options);

}  // namespace gbr::cli
