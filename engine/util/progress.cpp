#include "util/progress.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <utility>

#include <unistd.h>

namespace gbr {
namespace {

constexpr int kBarWidth = 20;

double steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int percentOf(std::uint64_t done, std::uint64_t total) {
    return total == 0 ? 100 : int(std::min(done, total) * 100 / total);
}

// "0.4 s", "12 s", "3 min 05 s".
std::string duration(double s) {
    char text[32];
    if (s < 10.0) std::snprintf(text, sizeof text, "%.1f s", std::max(s, 0.0));
    else if (s < 120.0) std::snprintf(text, sizeof text, "%.0f s", s);
    else std::snprintf(text, sizeof text, "%.0f min %02.0f s", std::floor(s / 60.0), std::fmod(s, 60.0));
    return text;
}

// GBR_PROGRESS_DELAY_S replaces the one-second delay, so that tests can see the line of a
// short run (docs/cli.md).
double delayFromEnvironment() {
    const char* text = std::getenv("GBR_PROGRESS_DELAY_S");
    if (!text || !*text) return 1.0;
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    return *end == '\0' && v >= 0.0 && std::isfinite(v) ? v : 1.0;
}

}  // namespace

ProgressReporter::ProgressReporter(std::string label, std::uint64_t total, bool quiet)
    : ProgressReporter(std::move(label), total, stderr, !quiet && ::isatty(STDERR_FILENO) == 1,
                       Options{.delay_s = delayFromEnvironment(), .tick_s = 0.5, .clock = {}}) {}

ProgressReporter::ProgressReporter(std::string label, std::uint64_t total, std::FILE* stream,
                                   bool enabled, Options options)
    : label_(std::move(label)),
      total_(total),
      stream_(stream),
      enabled_(enabled && stream),
      options_(std::move(options)) {
    start_ = now();
    if (enabled_ && options_.tick_s > 0.0) ticker_ = std::thread([this] { tick(); });
}

ProgressReporter::~ProgressReporter() { finish(); }

double ProgressReporter::now() const { return options_.clock ? options_.clock() : steadySeconds(); }

std::string ProgressReporter::formatLine(const std::string& label, std::uint64_t done,
                                         std::uint64_t total, const std::string& stage,
                                         double moved_s, double elapsed_s, bool finished) {
    const int percent = percentOf(done, total);
    const int filled = percent * kBarWidth / 100;
    std::string line = label + ": " + std::to_string(percent) + "% [" +
                       std::string(std::size_t(filled), '#') +
                       std::string(std::size_t(kBarWidth - filled), ' ') + "] ";
    if (!stage.empty() && !finished) line += stage + ", ";
    line += duration(elapsed_s);
    if (!finished && done > 0 && done < total) {
        const double left = moved_s * double(total - done) / double(done) - (elapsed_s - moved_s);
        if (left > 0.0) line += ", about " + duration(left) + " left";
    }
    return line;
}

void ProgressReporter::draw(bool final) {
    const std::string line =
        formatLine(label_, done_.load(std::memory_order_relaxed), total_.load(std::memory_order_relaxed),
                   stage_, moved_.load(std::memory_order_relaxed), now() - start_, final);
    // "\x1b[K" erases what a longer earlier line left on the right (the stream is a terminal).
    std::fprintf(stream_, "\r%s\x1b[K%s", line.c_str(), final ? "\n" : "");
    std::fflush(stream_);
    shown_ = true;
}

void ProgressReporter::advance(std::uint64_t n) {
    if (!enabled_) return;
    const std::uint64_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
    moved_.store(now() - start_, std::memory_order_relaxed);
    const int percent = percentOf(done, total_.load(std::memory_order_relaxed));
    // Only the thread that moves the percentage forward draws; the others return at once
    // without taking the lock.
    int reached = percent_.load(std::memory_order_relaxed);
    while (percent > reached) {
        if (percent_.compare_exchange_weak(reached, percent, std::memory_order_relaxed)) {
            std::lock_guard lock(mutex_);
            if (!finished_ && now() - start_ >= options_.delay_s) draw(false);
            return;
        }
    }
}

void ProgressReporter::step(std::uint64_t done, std::uint64_t total, std::string stage) {
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    if (finished_) return;
    total_.store(total, std::memory_order_relaxed);
    if (done != done_.load(std::memory_order_relaxed)) moved_.store(now() - start_, std::memory_order_relaxed);
    done_.store(done, std::memory_order_relaxed);
    percent_.store(percentOf(done, total), std::memory_order_relaxed);
    stage_ = std::move(stage);
    if (now() - start_ >= options_.delay_s) draw(false);
}

void ProgressReporter::tick() {
    std::unique_lock lock(mutex_);
    const auto period = std::chrono::duration<double>(options_.tick_s);
    while (!wake_.wait_for(lock, period, [this] { return finished_; }))
        if (now() - start_ >= options_.delay_s) draw(false);
}

void ProgressReporter::finish() {
    if (!enabled_) return;
    {
        std::lock_guard lock(mutex_);
        if (finished_) return;
        finished_ = true;
        if (shown_) draw(true);
    }
    wake_.notify_all();
    if (ticker_.joinable()) ticker_.join();
}

}  // namespace gbr
