// Progress of long work on stderr (SPEC 1: reference renders and benchmarks show progress
// when stderr is a terminal, never with --quiet).
//
// Prints "label: 42%", rewriting the line with '\r' only when the whole percentage changes,
// and ends the line when finished. advance() may be called from any thread; when the reporter
// is disabled it is one branch, so hot loops may call it per row or per tile.
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace gbr {

class ProgressReporter {
public:
    // Enabled when !quiet and stderr is a terminal.
    ProgressReporter(std::string label, std::uint64_t total, bool quiet);
    // For tests and redirection: reports to `stream` when `enabled`, whatever it is.
    ProgressReporter(std::string label, std::uint64_t total, std::FILE* stream, bool enabled);
    ~ProgressReporter();
    ProgressReporter(const ProgressReporter&) = delete;
    ProgressReporter& operator=(const ProgressReporter&) = delete;

    bool enabled() const { return enabled_; }
    void advance(std::uint64_t n = 1);
    // Shows the final percentage (100% when all work was advanced) and ends the line; later
    // calls do nothing. The destructor calls it, so an early return leaves a clean terminal.
    void finish();

private:
    void print(int percent);

    std::string label_;
    std::uint64_t total_;
    std::FILE* stream_;
    bool enabled_;
    std::atomic<std::uint64_t> done_{0};
    std::atomic<int> shown_{-1};
    std::mutex print_mutex_;  // keeps lines whole when threads cross a percentage together
    bool finished_ = false;   // guarded by print_mutex_
};

}  // namespace gbr
