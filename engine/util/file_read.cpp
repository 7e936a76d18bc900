#include "util/file_read.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace gbr {
namespace {

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};

std::string mebibytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

Result<std::string> readFileCapped(const std::filesystem::path& path, std::size_t max_bytes) {
    const std::string name = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return badInput(name + ": is a directory, not a file");
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(name.c_str(), "rb"));
    if (!file) return badInput(name + ": cannot open: " + std::strerror(errno));

    // Read in chunks rather than trusting the reported size: pipes and special files have
    // none, and a file may grow while it is read.
    std::string bytes;
    char chunk[1 << 16];
    while (true) {
        const std::size_t got = std::fread(chunk, 1, sizeof chunk, file.get());
        if (got > 0) {
            if (bytes.size() + got > max_bytes)
                return badInput(name + ": file is larger than the limit of " + mebibytes(max_bytes));
            bytes.append(chunk, got);
        }
        if (got < sizeof chunk) break;
    }
    if (std::ferror(file.get())) return badInput(name + ": read error: " + std::strerror(errno));
    return bytes;
}

}  // namespace gbr
