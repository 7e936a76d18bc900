// One class per subcommand: it declares its options on the CLI11 app and runs when chosen.
#pragma once

#include "util/error.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <vector>

namespace gbr::cli {

class Subcommand {
public:
    virtual ~Subcommand() = default;
    virtual void attach(CLI::App& app) = 0;
    // The process exit status: by default, execute()'s error mapped to SPEC 1's codes (its
    // message printed), or 0.
    virtual int run();
    virtual Result<void> execute() { return {}; }
    bool parsed() const { return command_ && command_->parsed(); }

protected:
    CLI::App* command_ = nullptr;
};

std::unique_ptr<Subcommand> makeRenderCommand();
std::unique_ptr<Subcommand> makeInfoCommand();
std::unique_ptr<Subcommand> makeReferenceCommand();
std::unique_ptr<Subcommand> makeDiffCommand();
std::unique_ptr<Subcommand> makeDumpCommand();
std::unique_ptr<Subcommand> makeBenchCommand();
std::unique_ptr<Subcommand> makeViewCommand();

inline std::vector<std::unique_ptr<Subcommand>> makeSubcommands() {
    std::vector<std::unique_ptr<Subcommand>> all;
    all.push_back(makeRenderCommand());
    all.push_back(makeDumpCommand());
    all.push_back(makeReferenceCommand());
    all.push_back(makeDiffCommand());
    all.push_back(makeBenchCommand());
    all.push_back(makeInfoCommand());
    all.push_back(makeViewCommand());
    return all;
}

}  // namespace gbr::cli
