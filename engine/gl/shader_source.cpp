#include "gl/shader_source.h"

#include "util/light_kinds.h"
#include "util/resources.h"
#include "util/shading_constants.h"

#include <optional>
#include <set>
#include <sstream>

namespace gbr::gl {

namespace {

// Files that shaders include but that are generated from C++, not embedded: their text comes
// from the one C++ source of what they hold. Looked up before the embedded files.
std::optional<std::string> generatedShaderSource(std::string_view path) {
    if (path == "generated/shading_constants.glsl") return shadingConstantsGlsl();
    if (path == "generated/light_kinds.glsl") return lightKindsGlsl();
    return std::nullopt;
}

// GLSL #line takes a source-string number, not a name: files are numbered in the order they
// are first included, and the numbering is written as a comment at the top.
struct Assembler {
    std::set<std::string> included;
    std::vector<std::string> files;
    std::string out;

    Result<void> append(const std::string& path, int depth) {
        if (depth > 16) return runtimeError("shaders/" + path + ": #include nested too deeply");
        if (auto generated = generatedShaderSource(path)) return appendText(path, *generated, depth);
        auto text = findResource("shaders/" + path);
        if (!text) return runtimeError("shaders/" + path + ": no such embedded shader");
        return appendText(path, std::string(*text), depth);
    }

    Result<void> appendText(const std::string& path, const std::string& text, int depth) {
        const int file_number = int(files.size());
        files.push_back(path);
        out += "#line 1 " + std::to_string(file_number) + "\n";
        std::istringstream lines{text};
        std::string line;
        int line_number = 0;
        while (std::getline(lines, line)) {
            ++line_number;
            const auto first = line.find_first_not_of(" \t");
            if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
                const auto open = line.find('"');
                const auto close = line.rfind('"');
                if (open == std::string::npos || close <= open)
                    return runtimeError("shaders/" + path + ":" + std::to_string(line_number) +
                                        ": malformed #include");
                const std::string target = line.substr(open + 1, close - open - 1);
                if (included.insert(target).second) {
                    auto ok = append(target, depth + 1);
                    if (!ok) return ok;
                }
                out += "#line " + std::to_string(line_number + 1) + " " +
                       std::to_string(file_number) + "\n";
                continue;
            }
            out += line;
            out += '\n';
        }
        return {};
    }

    std::string withHeader(const std::vector<std::string>& defines) const {
        std::string header = "#version 450 core\n// source strings:";
        for (std::size_t i = 0; i < files.size(); ++i)
            header += " " + std::to_string(i) + "=" + files[i];
        header += "\n";
        for (const std::string& d : defines) header += "#define " + d + "\n";
        return header + out;
    }
};

}  // namespace

Result<std::string> assembleShader(std::string_view path, const std::vector<std::string>& defines) {
    Assembler assembler;
    auto ok = assembler.append(std::string(path), 0);
    if (!ok) return std::unexpected(ok.error());
    return assembler.withHeader(defines);
}

Result<std::string> assembleShaderText(std::string_view name, std::string_view text,
                                       const std::vector<std::string>& defines) {
    Assembler assembler;
    auto ok = assembler.appendText(std::string(name), std::string(text), 0);
    if (!ok) return std::unexpected(ok.error());
    return assembler.withHeader(defines);
}

}  // namespace gbr::gl
