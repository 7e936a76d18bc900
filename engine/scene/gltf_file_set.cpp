#include "scene/gltf_file_set.h"

#include "util/file_read.h"

namespace gbr::gltf {
namespace {

// tinygltf looks a uri up as given and again as "./uri"; both name the same file.
std::string_view withoutDotSlash(std::string_view name) {
    while (name.starts_with("./")) name.remove_prefix(2);
    return name;
}

}  // namespace

std::filesystem::path FolderFileSet::resolve(const std::string& name) const {
    return folder_ / std::filesystem::path(std::string(withoutDotSlash(name)));
}

std::optional<std::uint64_t> FolderFileSet::size(const std::string& name) const {
    const std::filesystem::path path = resolve(name);
    std::error_code ec;
    // Not a regular file (a folder, /dev/zero, a fifo) counts as absent: it has no size to
    // check against a byteLength, and reading it could block or never end.
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) return std::nullopt;
    return bytes;
}

Result<std::string> FolderFileSet::read(const std::string& name) const {
    return readFileCapped(resolve(name), kMaxGltfFileBytes);
}

const std::string* MemoryFileSet::find(std::string_view name) const {
    const auto it = files_.find(withoutDotSlash(name));
    return it == files_.end() ? nullptr : &it->second;
}

std::optional<std::uint64_t> MemoryFileSet::size(const std::string& name) const {
    const std::string* bytes = find(name);
    if (!bytes) return std::nullopt;
    return bytes->size();
}

Result<std::string> MemoryFileSet::read(const std::string& name) const {
    const std::string* bytes = find(name);
    if (!bytes) return badInput(name + ": cannot open: no such file in the in-memory set");
    if (bytes->size() > kMaxGltfFileBytes)
        return badInput(name + ": file is larger than the limit of " +
                        std::to_string(kMaxGltfFileBytes >> 20) + " MiB");
    return *bytes;
}

}  // namespace gbr::gltf
