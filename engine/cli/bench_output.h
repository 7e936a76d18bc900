// gbr bench's files (SPEC 9): bench.json, bench.csv and the plots, written from the JSON rows,
// so that a run and a merge of shards (cli/bench_merge.h) write them the same way.
#pragma once

#include "cli/cli_common.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

#include <string>

namespace gbr::cli {

// bench.csv: a header and one line per row of doc["rows"] (the fields of bench.json's rows,
// in the columns docs/cli.md lists). A row that lacks a field or has one of another type
// throws nlohmann::json::exception (a merge reads rows from files: cli/bench_merge.cpp).
std::string benchCsv(const nlohmann::json& rows);

// `doc` as out_dir/bench.json and its rows as out_dir/bench.csv, each atomically.
Result<void> writeBenchFiles(const std::string& out_dir, const nlohmann::json& doc);

// The plots of out_dir/bench.json, drawn by scripts/plot_bench.py with matplotlib; a missing
// script or plotter is a warning (the numbers do not depend on it).
void plotBench(const std::string& out_dir, const CommonOptions& options);

}  // namespace gbr::cli
