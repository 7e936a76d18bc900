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

class Program : public GlObject<detail::deleteProgram> {
public:
    Program() = default;
    // Compiles and links; the error carries the driver's log with the stage name.
    static Result<Program> build(std::string_view label, const ShaderStageSource& a,
                                 const ShaderStageSource& b);
    void use() const { glUseProgram(id()); }
    GLint location(const char* name) const { return glGetUniformLocation(id(), name); }
    void set(const char* name, int v) const { glProgramUniform1i(id(), location(name), v); }
    void set(const char* name, unsigned v) const { glProgramUniform1ui(id(), location(name), v); }
    void set(const char* name, float v) const { glProgramUniform1f(id(), location(name), v); }
    void set(const char* name, const glm::vec4& v) const {
        glProgramUniform4f(id(), location(name), v.x, v.y, v.z, v.w);
    }
    void set(const char* name, const glm::mat3& m) const {
        glProgramUniformMatrix3fv(id(), location(name), 1, GL_FALSE, &m[0][0]);
    }
    void set(const char* name, const glm::mat4& m) const {
        glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, &m[0][0]);
    }

private:
    explicit Program(GLuint id) : GlObject(id) {}
};

}  // namespace gbr::gl
