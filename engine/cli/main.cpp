#include "cli/commands.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

// gbr allocates and frees frame-sized buffers every frame (the readback's images, the CPU
// tonemap's). By default glibc serves each one above its mmap threshold (128 KiB, rising to
// at most 32 MiB) with a fresh mapping and unmaps it on free, and returns a freed heap top
// above 128 KiB to the system, so every frame page-faults its buffers in again: at 1280x720
// the readback's two RGBA32F buffers took 15-24 ms that way against 1.5 ms into a reused one,
// and the cost swung with the machine's load (docs/benchmarks.md, "The readback"). Serving
// them from the heap and keeping freed memory there makes a frame reuse the last frame's
// pages. At most this much freed memory stays with the process.
void keepFrameSizedAllocations() {
#if defined(__GLIBC__)
    constexpr int kKeep = 512 << 20;
    mallopt(M_MMAP_THRESHOLD, kKeep);
    mallopt(M_TRIM_THRESHOLD, kKeep);
#endif
}

}  // namespace

int main(int argc, char** argv) {
    keepFrameSizedAllocations();
    return gbr::runCli(argc, argv);
}
