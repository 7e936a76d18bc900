#include "util/progress.h"

#include <algorithm>
#include <utility>

#include <unistd.h>

namespace gbr {

ProgressReporter::ProgressReporter(std::string label, std::uint64_t total, bool quiet)
    : ProgressReporter(std::move(label), total, stderr, !quiet && ::isatty(STDERR_FILENO) == 1) {}

ProgressReporter::ProgressReporter(std::string label, std::uint64_t total, std::FILE* stream,
                                   bool enabled)
    : label_(std::move(label)), total_(total), stream_(stream), enabled_(enabled && stream) {}

ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::advance(std::uint64_t n) {
    if (!enabled_) return;
    std::uint64_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
    int percent = total_ == 0 ? 100 : int(std::min<std::uint64_t>(done, total_) * 100 / total_);
    // Only the thread that moves the shown percentage forward prints; the others return at
    // once without taking the lock.
    int shown = shown_.load(std::memory_order_relaxed);
    while (percent > shown) {
        if (shown_.compare_exchange_weak(shown, percent, std::memory_order_relaxed)) {
            print(percent);
            return;
        }
    }
}

void ProgressReporter::print(int percent) {
    std::lock_guard lock(print_mutex_);
    if (finished_) return;
    // A later percentage may already be on screen if threads raced to the lock.
    if (percent < shown_.load(std::memory_order_relaxed)) return;
    std::fprintf(stream_, "\r%s: %d%%", label_.c_str(), percent);
    std::fflush(stream_);
}

void ProgressReporter::finish() {
    if (!enabled_) return;
    std::lock_guard lock(print_mutex_);
    if (finished_) return;
    finished_ = true;
    // Work that stopped early (an error) ends at the share really done, not at 100%.
    std::uint64_t done = std::min(done_.load(std::memory_order_relaxed), total_);
    int percent = total_ == 0 ? 100 : int(done * 100 / total_);
    shown_.store(percent, std::memory_order_relaxed);
    std::fprintf(stream_, "\r%s: %d%%\n", label_.c_str(), percent);
    std::fflush(stream_);
}

}  // namespace gbr
