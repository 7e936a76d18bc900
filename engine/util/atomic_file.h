// Atomic file output (SPEC 1: "nothing is ever half-written").
//
// The content goes to a temporary file in the output's own folder (so the final rename never
// crosses a file system), is flushed to disk with fsync, and is renamed over the output only
// when complete. On any failure the temporary is removed and an existing output is left
// byte-identical. Errors name the output file and the OS reason, with ExitCode::Runtime.
#pragma once

#include "util/error.h"

#include <filesystem>
#include <functional>
#include <string_view>

namespace gbr {

// Writes the output through a library that wants a path of its own (OpenEXR, stb): `writer`
// receives the temporary's path and must write the complete file there. An error it returns
// is passed on unchanged (it should name `path`, not the temporary); an exception it throws
// is caught and reported.
Result<void> writeFileAtomically(
    const std::filesystem::path& path,
    const std::function<Result<void>(const std::filesystem::path& temp)>& writer);

// Writes `bytes` as the whole content of `path`.
Result<void> writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// Checks, before any work is done, that `path` can later be written by writeFileAtomically,
// so a bad output path fails in milliseconds instead of after a long render. Each cause has
// its own message naming `path`: it is a folder; it exists but is not a regular file (a
// device, a FIFO); its folder is missing or is not a folder; the folder refuses new files
// (no permission, read-only file system, a virtual file system such as /proc, full). The
// folder is probed by creating and removing a hidden temporary file there, the same call the
// atomic write makes, so the answer is the kernel's and not a guess from permission bits
// (which root ignores, and which /proc does not reflect). ExitCode::Runtime, as for any
// failed write.
Result<void> checkOutputPath(const std::filesystem::path& path);

}  // namespace gbr
