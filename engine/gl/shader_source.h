// Assembles GLSL from the sources embedded in the binary: `#version 450 core`, the variant's
// #defines, then the file with every `#include "common/x.glsl"` expanded once (include guards
// are implicit) and #line markers so compiler messages point at the right file and line.
// `#include "generated/shading_constants.glsl"` is answered from C++
// (util/shading_constants.h), not from a file: the constants GLSL and C++ share.
#pragma once

#include "util/error.h"

#include <string>
#include <string_view>
#include <vector>

namespace gbr::gl {

// `path` is relative to shaders/, e.g. "geometry.frag". Defines are names or "NAME VALUE".
Result<std::string> assembleShader(std::string_view path, const std::vector<std::string>& defines);
// The same for a main file given as text (`name` only labels it), its #includes resolved as
// above: how a test runs the renderer's GLSL functions from a harness of its own.
Result<std::string> assembleShaderText(std::string_view name, std::string_view text,
                                       const std::vector<std::string>& defines);

}  // namespace gbr::gl
