#include "gl/program.h"

#include <vector>

namespace gbr::gl {

namespace {

std::string shaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(length > 0 ? length : 0), '\0');
    if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
    return log;
}

Result<GLuint> compile(const ShaderStageSource& s) {
    GLuint shader = glCreateShader(s.stage);
    const char* text = s.source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::string log = shaderLog(shader);
        glDeleteShader(shader);
        return runtimeError(s.name + ": shader does not compile:\n" + log);
    }
    return shader;
}

}  // namespace

Result<Program> Program::build(std::string_view label, const ShaderStageSource& a,
                               const ShaderStageSource& b) {
    auto first = compile(a);
    if (!first) return std::unexpected(first.error());
    auto second = compile(b);
    if (!second) {
        glDeleteShader(*first);
        return std::unexpected(second.error());
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, *first);
    glAttachShader(program, *second);
    glLinkProgram(program);
    glDetachShader(program, *first);
    glDetachShader(program, *second);
    glDeleteShader(*first);
    glDeleteShader(*second);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(length > 0 ? length : 0), '\0');
        if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
        glDeleteProgram(program);
        return runtimeError(std::string(label) + ": program does not link:\n" + log);
    }
    setLabel(GL_PROGRAM, program, label);
    return Program(program);
}

}  // namespace gbr::gl
