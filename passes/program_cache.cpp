#include "passes/program_cache.h"

#include "gl/shader_source.h"

namespace gbr {

namespace {

Result<gl::ShaderStageSource> stage(GLenum kind, const std::string& file, const std::vector<std::string>& defines) {
    auto source = gl::assembleShader(file, defines);
    if (!source) return std::unexpected(source.error());
    return gl::ShaderStageSource{kind, "shaders/" + file, std::move(*source)};
}

}  // namespace

Result<const gl::Program*> ProgramCache::get(const std::string& vertex, const std::string& fragment,
                                             const ShaderFeatures& features) {
    const std::string key = vertex + "+" + fragment + " [" + features.describe() + "]";
    if (auto it = programs_.find(key); it != programs_.end()) return &it->second;
    const auto defines = features.preludeDefines();
    auto vs = stage(GL_VERTEX_SHADER, vertex, defines);
    if (!vs) return std::unexpected(vs.error());
    auto fs = stage(GL_FRAGMENT_SHADER, fragment, defines);
    if (!fs) return std::unexpected(fs.error());
    auto program = gl::Program::build(key, *vs, *fs);
    if (!program) return std::unexpected(program.error());
    built_.push_back(key);
    return &programs_.emplace(key, std::move(*program)).first->second;
}

Result<const gl::Program*> ProgramCache::getCompute(const std::string& compute, const ShaderFeatures& features) {
    const std::string key = compute + " [" + features.describe() + "]";
    if (auto it = programs_.find(key); it != programs_.end()) return &it->second;
    auto cs = stage(GL_COMPUTE_SHADER, compute, features.preludeDefines());
    if (!cs) return std::unexpected(cs.error());
    auto program = gl::Program::buildCompute(key, *cs);
    if (!program) return std::unexpected(program.error());
    built_.push_back(key);
    return &programs_.emplace(key, std::move(*program)).first->second;
}

}  // namespace gbr
