// Programs built on first use and kept for the context's lifetime, keyed by the stage files
// and the variant, so repeated frames (bench, viewer) never recompile.
#pragma once

#include "frame/shader_variant.h"
#include "gl/program.h"
#include "util/error.h"

#include <map>
#include <string>
#include <vector>

namespace gbr {

class ProgramCache {
public:
    // A vertex + fragment program over shaders/VERTEX and shaders/FRAGMENT.
    Result<const gl::Program*> get(const std::string& vertex, const std::string& fragment,
                                   const ShaderFeatures& features);
    // A compute program over shaders/COMPUTE.
    Result<const gl::Program*> getCompute(const std::string& compute, const ShaderFeatures& features);
    // Every variant built so far, as "vertex+fragment [features]", for --explain and stats.
    const std::vector<std::string>& built() const { return built_; }

private:
    std::map<std::string, gl::Program> programs_;
    std::vector<std::string> built_;
};

}  // namespace gbr
