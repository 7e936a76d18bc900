#include "util/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <memory>
#include <random>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace gbr {
namespace {

namespace fs = std::filesystem;

std::string osReason(int err) { return std::strerror(err); }

Error osError(const fs::path& path, const std::string& what, int err) {
    return Error{ExitCode::Runtime, path.string() + ": " + what + ": " + osReason(err)};
}

fs::path folderOf(const fs::path& path) {
    fs::path parent = path.parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// Closes a descriptor and removes the temporary unless released: every early return of the
// write path cleans up after itself.
class TemporaryFile {
public:
    TemporaryFile(fs::path path, int fd) : path_(std::move(path)), fd_(fd) {}
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile() {
        closeFd();
        if (!released_) ::unlink(path_.c_str());
    }
    const fs::path& path() const { return path_; }
    int fd() const { return fd_; }
    // Returns the errno of a failed close, 0 on success.
    int closeFd() {
        if (fd_ < 0) return 0;
        int rc = ::close(fd_);
        fd_ = -1;
        return rc == 0 ? 0 : errno;
    }
    void release() { released_ = true; }

private:
    fs::path path_;
    int fd_ = -1;
    bool released_ = false;
};

// A hidden, unique name beside the output. open(O_EXCL) with mode 0666 lets the umask decide
// the final permissions, as for any freshly created file (mkstemp would force 0600). Returns
// 0, or the errno of the last attempt.
int openTemporary(const fs::path& path, std::unique_ptr<TemporaryFile>& out) {
    static std::atomic<unsigned> counter{0};
    thread_local std::mt19937_64 rng{std::random_device{}()};
    const fs::path folder = folderOf(path);
    int last_error = EEXIST;
    for (int attempt = 0; attempt < 100; ++attempt) {
        // Built by append(): GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
        std::string name;
        name.append(".").append(path.filename().string()).append(".tmp-");
        name.append(std::to_string(::getpid())).append("-").append(std::to_string(counter++));
        name.append("-").append(std::to_string(rng() % 1000000));
        fs::path temp = folder / name;
        int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            out = std::make_unique<TemporaryFile>(temp, fd);
            return 0;
        }
        last_error = errno;
        if (last_error != EEXIST) break;
    }
    return last_error;
}

// Why `folder`, which exists, refuses new files, in words: strerror's "No such file or
// directory" (what /proc answers) would send the user looking for the wrong thing.
std::string refusal(int err, const fs::path& folder) {
    const std::string name = folder.string();
    switch (err) {
    case EACCES:
    case EPERM: return "no permission to create files in the folder " + name;
    case EROFS: return "the folder " + name + " is on a read-only file system";
    case ENOENT:
    case ENOTSUP: return "the folder " + name + " does not accept new files (a virtual file system?)";
    case ENOSPC:
    case EDQUOT: return "no space left for new files in the folder " + name;
    default: return "cannot create files in the folder " + name + ": " + osReason(err);
    }
}

Result<std::unique_ptr<TemporaryFile>> createTemporary(const fs::path& path) {
    std::unique_ptr<TemporaryFile> temp;
    if (int err = openTemporary(path, temp))
        return std::unexpected(
            osError(path, "cannot create a temporary file in " + folderOf(path).string(), err));
    return temp;
}

int fsyncPath(const fs::path& p, int flags) {
    int fd = ::open(p.c_str(), flags | O_CLOEXEC);
    if (fd < 0) return errno;
    int err = ::fsync(fd) == 0 ? 0 : errno;
    ::close(fd);
    return err;
}

// Renames the finished temporary over the output, then syncs the folder so the new name
// itself survives a crash (best effort: some file systems refuse fsync on directories).
Result<void> commit(TemporaryFile& temp, const fs::path& path) {
    if (::rename(temp.path().c_str(), path.c_str()) != 0)
        return std::unexpected(osError(path, "cannot rename the finished file into place", errno));
    temp.release();
    (void)fsyncPath(folderOf(path), O_RDONLY | O_DIRECTORY);
    return {};
}

}  // namespace

Result<void> checkOutputPath(const fs::path& path) {
    const std::string name = path.string();
    const auto refuse = [&](const std::string& problem) {
        return runtimeError(name + ": cannot write the output here: " + problem);
    };
    if (name.empty()) return runtimeError("the output path is empty");
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (fs::is_directory(status))
        return refuse("it is a folder; give a file name (inside it, if that is the place)");
    if (fs::exists(status) && !fs::is_regular_file(status))
        return refuse("it exists and is not a regular file (a device, socket or pipe)");
    const fs::path folder = folderOf(path);
    const fs::file_status folder_status = fs::status(folder, ec);
    if (!fs::exists(folder_status)) return refuse("the folder " + folder.string() + " does not exist");
    if (!fs::is_directory(folder_status)) return refuse(folder.string() + " is not a folder");
    // The probe is the very temporary the atomic write will create; it is removed at once.
    std::unique_ptr<TemporaryFile> probe;
    if (int err = openTemporary(path, probe))
        return refuse(refusal(err, folder));
    return {};
}

Result<void> writeFileAtomically(
    const fs::path& path,
    const std::function<Result<void>(const fs::path& temp)>& writer) {
    auto temp = createTemporary(path);
    if (!temp) return std::unexpected(temp.error());
    TemporaryFile& file = **temp;
    // The library reopens the path itself; our descriptor only reserved the name.
    if (int err = file.closeFd()) return std::unexpected(osError(path, "cannot write", err));
    try {
        if (auto written = writer(file.path()); !written) return written;
    } catch (const std::exception& e) {
        return runtimeError(path.string() + ": cannot write: " + e.what());
    } catch (...) {
        return runtimeError(path.string() + ": cannot write: unknown failure");
    }
    if (int err = fsyncPath(file.path(), O_RDONLY))
        return std::unexpected(osError(path, "cannot flush to disk", err));
    return commit(file, path);
}

Result<void> writeFileAtomically(const fs::path& path, std::string_view bytes) {
    auto temp = createTemporary(path);
    if (!temp) return std::unexpected(temp.error());
    TemporaryFile& file = **temp;
    while (!bytes.empty()) {
        ssize_t n = ::write(file.fd(), bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return std::unexpected(osError(path, "cannot write", errno));
        }
        bytes.remove_prefix(std::size_t(n));
    }
    if (::fsync(file.fd()) != 0)
        return std::unexpected(osError(path, "cannot flush to disk", errno));
    if (int err = file.closeFd()) return std::unexpected(osError(path, "cannot write", err));
    return commit(file, path);
}

}  // namespace gbr
