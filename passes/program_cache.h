// Programs built on first use and kept for the context's lifetime, keyed by the stage files
// and the variant's defines, so repeated frames (bench, viewer) never recompile.
#pragma once

#include "gl/program.h"
#include "passes/shader_variant.h"
#include "util/error.h"

#include <map>
#include <string>
#include <vector>

namespace gbr {

class ProgramCache {
public:
    Result<const gl::Program*> get(const std::string& vertex, const std::string& fragment,
                                   const ShaderFeatures& features);
    // Every variant built so far, as "vertex+fragment [features]", for --explain and stats.
    const std::vector<std::string>& built() const { return built_; }

private:
    std::map<std::string, gl::Program> programs_;
    std::vector<std::string> built_;
};

}  // namespace gbr
