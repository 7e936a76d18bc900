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

namespace {

// Links the compiled stages (deleting them), or returns the driver's link log.
Result<Program> linkStages(std::string_view label, const std::vector<GLuint>& shaders) {
    GLuint program = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(program, s);
    glLinkProgram(program);
    for (GLuint s : shaders) {
        glDetachShader(program, s);
        glDeleteShader(s);
    }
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
    return Program::adopt(program);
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
    return linkStages(label, {*first, *second});
}

Result<Program> Program::buildCompute(std::string_view label, const ShaderStageSource& compute) {
    auto shader = compile(compute);
    if (!shader) return std::unexpected(shader.error());
    return linkStages(label, {*shader});
}

}  // namespace gbr::gl
