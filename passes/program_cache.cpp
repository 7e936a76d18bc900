#include "passes/program_cache.h"

#include "gl/shader_source.h"

namespace gbr {

Result<const gl::Program*> ProgramCache::get(const std::string& vertex, const std::string& fragment,
                                             const ShaderFeatures& features) {
    const std::string key = vertex + "+" + fragment + " [" + features.describe() + "]";
    if (auto it = programs_.find(key); it != programs_.end()) return &it->second;
    const auto defines = features.defines();
    auto vs = gl::assembleShader(vertex, defines);
    if (!vs) return std::unexpected(vs.error());
    auto fs = gl::assembleShader(fragment, defines);
    if (!fs) return std::unexpected(fs.error());
    auto program = gl::Program::build(key, {GL_VERTEX_SHADER, "shaders/" + vertex, *vs},
                                      {GL_FRAGMENT_SHADER, "shaders/" + fragment, *fs});
    if (!program) return std::unexpected(program.error());
    built_.push_back(key);
    return &programs_.emplace(key, std::move(*program)).first->second;
}

}  // namespace gbr
