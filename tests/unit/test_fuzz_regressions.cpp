// Every input a fuzzer found a bug with (tests/data/fuzz-regressions/<target>/), replayed
// through the same entry point and property checks as the fuzz target (tests/fuzz/
// fuzz_inputs.h). In the sanitizer run (scripts/sanitize.sh) this also replays them under
// ASan and UBSan. docs/hardening.md lists what each file found.
#include "fuzz/fuzz_inputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gbr::test {
namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(GBR_SOURCE_DIR) / "tests/data/fuzz-regressions";

std::string readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

TEST(FuzzRegressions, EveryCommittedFindingPassesItsTarget) {
    std::size_t replayed = 0;
    for (const char* target : {"scene_json", "gltf", "glb", "image"}) {
        const fs::path dir = kRegressions / target;
        if (!fs::is_directory(dir)) continue;
        for (const auto& entry : fs::directory_iterator(dir)) {
            if (!entry.is_regular_file()) continue;
            const auto violation = fuzz::runInput(target, readBytes(entry.path()));
            EXPECT_FALSE(violation.has_value())
                << entry.path() << ": " << violation.value_or("");
            ++replayed;
        }
    }
    // The folder holds at least the first finding (an unknown PNG chunk type with a newline).
    EXPECT_GE(replayed, 1u);
}

TEST(FuzzRegressions, BrokenPropertiesAreReported) {
    // The checks themselves must be able to fail: an unknown target is a violation.
    EXPECT_TRUE(fuzz::runInput("no-such-target", "").has_value());
    // And ordinary refusals are not: empty inputs are refused with a proper message.
    for (const char* target : {"scene_json", "gltf", "glb", "image"})
        EXPECT_FALSE(fuzz::runInput(target, "").has_value()) << target;
}

}  // namespace
}  // namespace gbr::test
