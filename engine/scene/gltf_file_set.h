// Where the files a glTF names by relative `uri` (external .bin buffers, images) come from: the
// folder the .gltf lies in, or a set held in memory (fuzzing, tests, assets from an archive).
#pragma once

#include "util/error.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace gbr::gltf {

// Largest .glb/.gltf/.bin/image file read (the GLB format itself stops at 4 GiB).
inline constexpr std::size_t kMaxGltfFileBytes = std::size_t(2) << 30;

class FileSet {
public:
    virtual ~FileSet() = default;
    // `name` is the uri as the glTF writes it, percent-decoded ("textures/a b.png").
    // Its size in bytes, or nullopt when the set has no such (regular) file.
    virtual std::optional<std::uint64_t> size(const std::string& name) const = 0;
    // Its bytes, at most kMaxGltfFileBytes; an error names the file.
    virtual Result<std::string> read(const std::string& name) const = 0;
    // Where `name` was looked for, for messages ("models/textures/a.png"); "" when the set has
    // no place to name (in memory).
    virtual std::string tried(const std::string& name) const {
        (void)name;
        return {};
    }
};

// The files of a folder on disk (names relative to it; absolute names as they are).
class FolderFileSet final : public FileSet {
public:
    explicit FolderFileSet(std::filesystem::path folder) : folder_(std::move(folder)) {}
    std::optional<std::uint64_t> size(const std::string& name) const override;
    Result<std::string> read(const std::string& name) const override;
    std::string tried(const std::string& name) const override { return resolve(name).string(); }

private:
    std::filesystem::path resolve(const std::string& name) const;
    std::filesystem::path folder_;
};

// Files held in memory, by name. Names are matched exactly, after dropping a leading "./".
class MemoryFileSet final : public FileSet {
public:
    MemoryFileSet() = default;
    explicit MemoryFileSet(std::map<std::string, std::string, std::less<>> files)
        : files_(std::move(files)) {}
    void add(std::string name, std::string bytes) { files_[std::move(name)] = std::move(bytes); }
    std::optional<std::uint64_t> size(const std::string& name) const override;
    Result<std::string> read(const std::string& name) const override;

private:
    const std::string* find(std::string_view name) const;
    std::map<std::string, std::string, std::less<>> files_;
};

}  // namespace gbr::gltf
