// Assembles GLSL from the sources embedded in the binary: `#version 450 core`, the variant's
// #defines, then the file with every `#include "common/x.glsl"` expanded once (include guards
// are implicit) and #line markers so compiler messages point at the right file and line.
#pragma once

#include "util/error.h"

#include <string>
#include <string_view>
#include <vector>

namespace gbr::gl {

// `path` is relative to shaders/, e.g. "geometry.frag". Defines are names or "NAME VALUE".
Result<std::string> assembleShader(std::string_view path, const std::vector<std::string>& defines);

}  // namespace gbr::gl
