// Files compiled into the binary (shaders/, the built-in scenes), looked up by their path
// relative to the repository root, e.g. "shaders/common/shading.glsl".
#pragma once

#include <map>
#include <optional>
#include <string_view>

namespace gbr {

const std::map<std::string_view, std::string_view>& embeddedResources();

inline std::optional<std::string_view> findResource(std::string_view path) {
    const auto& table = embeddedResources();
    auto it = table.find(path);
    if (it == table.end()) return std::nullopt;
    return it->second;
}

}  // namespace gbr
