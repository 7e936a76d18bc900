// The option parser's errors in the form and words of SPEC 1: CLI11 says "--output: At Most 1
// required but received 2"; gbr says "gbr: error: --output: given 2 times; give it once (see
// gbr render --help)". docs/cli.md lists the rewordings.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace gbr::cli {

// The message (without the "gbr: error: " prefix) for a CLI11 parse error raised by `app`;
// the options it names are looked up in the subcommand that was being parsed, for their type.
std::string plainParseError(const CLI::App& app, const CLI::ParseError& error);

}  // namespace gbr::cli
