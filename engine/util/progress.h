// Progress of long work on stderr (SPEC 1: any render, dump or reference that runs longer than
// about a second shows progress when stderr is a terminal, never with --quiet).
//
// One line, rewritten in place with '\r':
//
//     render: 42% [########            ] lighting pass, 4.1 s, about 5.6 s left
//
// (the percentage, the step running, the time so far, the estimate). Nothing is shown during
// the first second (work that ends sooner prints nothing at all); after that the line is
// redrawn whenever the whole percentage changes and, with a ticker, every half second, so
// that the time moves on during one long step (a GL pass). The estimate assumes the rest goes
// at the pace of what is done: made when the work last moved on, it counts down from there,
// and a step that runs past it drops it rather than show a wrong one.
// finish() ends the line, and only if one was shown. advance() may be called from any thread;
// when the reporter is disabled it is one branch, so hot loops may call it per row or per tile.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace gbr {

struct ProgressOptions {
    double delay_s = 0.0;  // nothing is shown before this many seconds have passed
    double tick_s = 0.0;   // > 0: a thread redraws the line this often
    std::function<double()> clock;  // seconds on a monotonic clock; empty: steady_clock
};

class ProgressReporter {
public:
    using Options = ProgressOptions;

    // Enabled when !quiet and stderr is a terminal; shown after 1 s, redrawn every 0.5 s.
    ProgressReporter(std::string label, std::uint64_t total, bool quiet);
    // For tests and redirection: reports to `stream` when `enabled`, whatever it is.
    ProgressReporter(std::string label, std::uint64_t total, std::FILE* stream, bool enabled,
                     Options options = {});
    ~ProgressReporter();
    ProgressReporter(const ProgressReporter&) = delete;
    ProgressReporter& operator=(const ProgressReporter&) = delete;

    bool enabled() const { return enabled_; }
    // `n` more units of the total are done.
    void advance(std::uint64_t n = 1);
    // Work in named steps: `done` of `total` steps are finished and `stage` runs now. The
    // total may grow as the work becomes known (a frame's passes once its graph is built).
    void step(std::uint64_t done, std::uint64_t total, std::string stage);
    // Ends the line (if one was shown) at the share really done: 100% when all work was
    // advanced, less when it stopped early. Later calls do nothing; the destructor calls it,
    // so an early return leaves a clean terminal.
    void finish();

    // The line without '\r' and the erase-to-end. `moved_s`: the time (since the start) at
    // which `done` last changed; `elapsed_s`: now.
    static std::string formatLine(const std::string& label, std::uint64_t done,
                                  std::uint64_t total, const std::string& stage, double moved_s,
                                  double elapsed_s, bool finished);

private:
    double now() const;
    void draw(bool final);  // caller holds mutex_
    void tick();

    std::string label_;
    std::atomic<std::uint64_t> total_;
    std::FILE* stream_;
    bool enabled_;
    Options options_;
    double start_ = 0.0;
    std::atomic<std::uint64_t> done_{0};
    std::atomic<double> moved_{0.0};  // seconds since start_ when done_ last changed
    std::atomic<int> percent_{-1};  // the whole percentage last reached by advance()
    std::mutex mutex_;              // keeps lines whole when threads draw together
    std::string stage_;             // guarded by mutex_
    bool shown_ = false;            // guarded by mutex_
    bool finished_ = false;         // guarded by mutex_
    std::condition_variable wake_;
    std::thread ticker_;
};

}  // namespace gbr
