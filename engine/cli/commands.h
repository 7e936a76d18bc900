// The `gbr` command line (SPEC 1): parses arguments, runs one subcommand, returns the exit status.
#pragma once

namespace gbr {
int runCli(int argc, char** argv);
}
