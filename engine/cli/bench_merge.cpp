#include "cli/bench_merge.h"

#include "cli/bench_output.h"
#include "util/file_read.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <set>

namespace gbr::cli {

namespace {

using nlohmann::json;

struct Shard {
    std::string file;  // DIR/bench.json, as messages name it
    json doc;
    std::size_t index = 0, count = 0;  // K/N
};

// Whether `object` has a whole number >= 0 at `key`; `out` receives it.
bool readCount(const json& object, const char* key, std::size_t& out) {
    if (!object.is_object() || !object.contains(key) || !object[key].is_number_unsigned()) return false;
    out = object[key].get<std::size_t>();
    return true;
}

Result<Shard> readShard(const std::string& dir) {
    Shard shard;
    shard.file = (std::filesystem::path(dir) / "bench.json").string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(shard.file, ec))
        return badInput(dir + ": no bench.json (a shard that did not run or did not finish?)");
    auto text = readFileCapped(shard.file, kMaxSceneFileBytes);
    if (!text) return std::unexpected(text.error());
    // bench.json nests 4 levels; a bound keeps a hostile "[[[[..." from the comparisons'
    // recursion (SPEC 11: untrusted input ends in a message).
    constexpr int kMaxDepth = 32;
    struct TooDeep {};
    try {
        shard.doc = json::parse(*text, [](int depth, json::parse_event_t, json&) {
            if (depth > kMaxDepth) throw TooDeep{};
            return true;
        });
    } catch (const TooDeep&) {
        return badInput(shard.file + ": invalid JSON: nested deeper than " + std::to_string(kMaxDepth) + " levels");
    } catch (const json::exception& e) {
        return badInput(shard.file + ": invalid JSON: " + e.what());
    }
    const json& doc = shard.doc;
    std::size_t total = 0;
    const bool known = doc.is_object() && doc.contains("row_set") && doc.contains("shard") &&
                       readCount(doc["row_set"], "rows", total) && readCount(doc["shard"], "index", shard.index) &&
                       readCount(doc["shard"], "count", shard.count);
    if (!known || shard.index < 1 || shard.index > shard.count || !doc["row_set"].contains("sweep") ||
        !doc["row_set"]["sweep"].is_object() || !doc.contains("rows") || !doc["rows"].is_array())
        return badInput(shard.file + ": not a gbr bench shard (row_set.rows, row_set.sweep, shard.index/count and "
                        "rows are required; written by gbr bench of this version)");
    return shard;
}

// The first option in which two sweeps differ, for the message.
std::string firstDifference(const json& a, const json& b) {
    for (const auto& [key, value] : a.items())
        if (!b.contains(key) || b[key] != value)
            return key + " " + value.dump() + " there, " + (b.contains(key) ? b[key].dump() : "absent") + " here";
    for (const auto& [key, value] : b.items())
        if (!a.contains(key)) return key + " absent there, " + value.dump() + " here";
    return "the row count";
}

std::string rowName(const json& row) {
    return row.value("label", std::string("?")) + ", " + std::to_string(row.value("lights", std::size_t(0))) +
           " lights";
}

}  // namespace

Result<void> mergeBenchShards(const std::vector<std::string>& dirs, const std::string& out_dir,
                              const CommonOptions& options) {
    std::vector<Shard> shards;
    for (const std::string& dir : dirs) {
        std::error_code ec;
        if (std::filesystem::equivalent(dir, out_dir, ec))
            return badInput("--out " + out_dir + ": is the shard folder " + dir +
                            ", whose bench.json the merge would replace; merge into another folder");
        auto shard = readShard(dir);
        if (!shard) return std::unexpected(shard.error());
        shards.push_back(std::move(*shard));
    }
    const Shard& first = shards.front();
    const json& row_set = first.doc["row_set"];
    const std::size_t total = row_set["rows"].get<std::size_t>();
    std::map<std::pair<std::size_t, std::size_t>, const Shard*> seen_shards;
    std::map<std::size_t, std::pair<const Shard*, const json*>> rows;  // index -> (its shard, the row)
    std::set<std::string> backends;
    for (const Shard& shard : shards) {
        if (shard.doc["row_set"] != row_set)
            return badInput(shard.file + ": from a different sweep than " + first.file + " (" +
                            firstDifference(row_set["sweep"], shard.doc["row_set"]["sweep"]) + ")");
        const auto [earlier, fresh] = seen_shards.emplace(std::pair{shard.index, shard.count}, &shard);
        if (!fresh)
            return badInput(shard.file + ": shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                            " is given twice (also " + earlier->second->file + ")");
        if (shard.doc.contains("backend") && shard.doc["backend"].is_string())
            backends.insert(shard.doc["backend"].get<std::string>());
        const json& shard_rows = shard.doc["rows"];
        for (std::size_t r = 0; r < shard_rows.size(); ++r) {
            const json& row = shard_rows[r];
            const std::string where = shard.file + ": rows[" + std::to_string(r) + "]";
            std::size_t index = 0;
            if (!readCount(row, "index", index) || index >= total)
                return badInput(where + ": no index in 0.." + std::to_string(total - 1) + " of the row set");
            try {
                benchCsv(json::array({row}));  // every field the outputs need, of its type
            } catch (const json::exception& e) {
                return badInput(where + ": " + e.what());
            }
            const auto [other, added] = rows.emplace(index, std::pair{&shard, &row});
            if (!added)
                return badInput("row " + std::to_string(index) + " (" + rowName(row) + ") is in " +
                                other->second.first->file + " and in " + shard.file +
                                " (overlapping shards: --shard with different N, or a shard run twice?)");
        }
    }
    if (rows.size() != total) {
        std::string missing;
        std::size_t listed = 0, absent = 0;
        for (std::size_t i = 0; i < total; ++i) {
            if (rows.count(i)) continue;
            ++absent;
            if (listed++ < 10)
                missing += (missing.empty() ? "" : ", ") + std::to_string(i) + " (shard " +
                           std::to_string(i % first.count + 1) + "/" + std::to_string(first.count) + ")";
        }
        return badInput("--merge: " + std::to_string(absent) + " of the " + std::to_string(total) +
                        " rows are in no shard given: row " + missing + (absent > 10 ? ", ..." : ""));
    }
    json merged = first.doc;
    merged["rows"] = json::array();
    for (const auto& [index, from] : rows) merged["rows"].push_back(*from.second);
    merged["shard"] = {{"index", 1}, {"count", 1}};
    json sources = json::array();
    for (const Shard& shard : shards) sources.push_back(shard.file);
    merged["merged_from"] = sources;
    std::string backend;
    for (const std::string& b : backends) backend += (backend.empty() ? "" : "; ") + b;
    merged["backend"] = backend;
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) return runtimeError("--out " + out_dir + ": cannot create the folder: " + ec.message());
    if (auto ok = writeBenchFiles(out_dir, merged); !ok) return ok;
    printNote(options, "merged " + std::to_string(total) + " rows of " + std::to_string(shards.size()) +
                           " shards into " + out_dir);
    plotBench(out_dir, options);
    return {};
}

}  // namespace gbr::cli
