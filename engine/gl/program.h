// A linked GL program built from assembled shader sources (see shader_source.h).
#pragma once

#include "gl/object.h"
#include "util/error.h"

#include <glm/glm.hpp>

#include <string>
#include <string_view>

namespace gbr::gl {

namespace detail {
inline void deleteProgram(GLuint id) { glDeleteProgram(id); }
}  // namespace detail

struct ShaderStageSource {
    GLenum stage = GL_VERTEX_SHADER;
    std::string name;    // e.g. "shaders/geometry.vert", for messages
    std::string source;  // complete, with #version and defines
};

class Program : public GlObject<detail::deleteProgram, ObjectKind::Program> {
public:
    Program() = default;
    // Compiles and links; the error carries the driver's log with the stage name.
    static Result<Program> build(std::string_view label, const ShaderStageSource& a,
                                 const ShaderStageSource& b);
    // A compute program (one GL_COMPUTE_SHADER stage).
    static Result<Program> buildCompute(std::string_view label, const ShaderStageSource& compute);
    void use() const { glUseProgram(id()); }
    // Runs a compute program over groups_x * groups_y * groups_z work groups; `barriers`
    // (GL_SHADER_STORAGE_BARRIER_BIT, ...) orders what later passes read after it.
    void dispatch(unsigned groups_x, unsigned groups_y, unsigned groups_z, GLbitfield barriers) const {
        use();
        glDispatchCompute(groups_x, groups_y, groups_z);
        if (barriers) glMemoryBarrier(barriers);
    }
    GLint location(const char* name) const { return glGetUniformLocation(id(), name); }
    void set(const char* name, int v) const { glProgramUniform1i(id(), location(name), v); }
    void set(const char* name, unsigned v) const { glProgramUniform1ui(id(), location(name), v); }
    void set(const char* name, float v) const { glProgramUniform1f(id(), location(name), v); }
    void set(const char* name, const glm::uvec2& v) const {
        glProgramUniform2ui(id(), location(name), v.x, v.y);
    }
    void set(const char* name, const glm::vec4& v) const {
        glProgramUniform4f(id(), location(name), v.x, v.y, v.z, v.w);
    }
    void set(const char* name, const glm::mat3& m) const {
        glProgramUniformMatrix3fv(id(), location(name), 1, GL_FALSE, &m[0][0]);
    }
    void set(const char* name, const glm::mat4& m) const {
        glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, &m[0][0]);
    }

    // Takes ownership of a linked program name (used by the builders).
    static Program adopt(GLuint id) { return Program(id); }

private:
    explicit Program(GLuint id) : GlObject(id) {}
};

}  // namespace gbr::gl
