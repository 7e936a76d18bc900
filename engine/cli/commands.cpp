#include "cli/commands.h"

#include "cli/cli_common.h"
#include "cli/parse_errors.h"
#include "cli/subcommands.h"
#include "platform/gl_context.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <new>
#include <stdexcept>

namespace gbr {

int cli::Subcommand::run() {
    auto ok = execute();
    if (ok) return 0;
    cli::printError(ok.error());
    return cli::exitCode(ok.error());
}

// SPEC 11: running out of memory anywhere in a command is an error (exit 1), not a crash.
// Sizes that depend on the input are checked before they are allocated; what remains is, for
// example, a process limit (ulimit -v) below what the scene or image size needs.
static int runGuarded(cli::Subcommand& command) {
    const char* problem = nullptr;
    try {
        return command.run();
    } catch (const std::bad_alloc&) {
        problem = "out of memory: the scene, image size or sample count needs more memory than "
                  "this process may use";
    } catch (const std::length_error&) {
        problem = "out of memory: an allocation beyond the largest possible size";
    }
    cli::printError(Error{ExitCode::Runtime, problem});
    return int(ExitCode::Runtime);
}

static std::string versionText() {
    std::string backends;
    for (const std::string& b : builtBackends()) backends += (backends.empty() ? "" : ", ") + b;
    return std::string("gbr ") + GBR_VERSION + " (" + GBR_BUILD_TYPE + " build; GL backends: " +
           backends + ")";
}

int runCli(int argc, char** argv) {
    CLI::App app{"gbr: a deferred-shading G-buffer renderer on OpenGL 4.5 core.", "gbr"};
    app.set_version_flag("--version", versionText(), "print the version, build type and GL backends, then exit");
    app.require_subcommand(1);
    app.fallthrough(false);
    std::vector<std::unique_ptr<cli::Subcommand>> commands = cli::makeSubcommands();
    for (auto& c : commands) c->attach(app);
    // CLI11 answers an unknown first word with "A subcommand is required"; name it instead.
    if (argc > 1) {
        bool known = false;
        std::string names;
        for (const CLI::App* sub : app.get_subcommands({})) {
            known |= sub->get_name() == argv[1];
            names += (names.empty() ? "" : ", ") + sub->get_name();
        }
        const std::string word = argv[1];
        const bool top_level_option = word == "-h" || word == "--help" || word == "--help-all" ||
                                      word == "--version";
        if (word.starts_with("-") && !top_level_option) {
            std::fprintf(stderr, "gbr: error: unknown option '%s' before the command (commands: %s; see gbr --help)\n",
                         word.c_str(), names.c_str());
            return int(ExitCode::BadInput);
        }
        if (!known && !word.starts_with("-")) {
            std::fprintf(stderr, "gbr: error: unknown command '%s' (commands: %s; see gbr --help)\n", word.c_str(),
                         names.c_str());
            return int(ExitCode::BadInput);
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "gbr: error: %s\n", cli::plainParseError(app, e).c_str());
        return int(ExitCode::BadInput);  // SPEC 1: bad usage exits 2
    }
    for (auto& c : commands)
        if (c->parsed()) return runGuarded(*c);
    return int(ExitCode::BadInput);
}

}  // namespace gbr
