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

}  // namespace gbr
