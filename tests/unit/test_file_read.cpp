// readFileCapped (util/file_read.h), through which every input file is read: a file above
// its cap, an endless one and a folder are refused with a message, never allocated.
#include "util/file_read.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace gbr {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMiB = std::size_t(1) << 20;

fs::path tempFile(const std::string& name, std::size_t bytes) {
    const fs::path path =
        fs::temp_directory_path() / ("gbr_file_read_" + std::to_string(::getpid()) + "_" + name);
    std::ofstream(path, std::ios::binary) << std::string(bytes, 'x');
    return path;
}

TEST(FileRead, AFileAtTheCapIsReadWhole) {
    const fs::path path = tempFile("at_cap", kMiB);
    auto bytes = readFileCapped(path, kMiB);
    ASSERT_TRUE(bytes) << bytes.error().message;
    EXPECT_EQ(bytes->size(), kMiB);
    fs::remove(path);
}

TEST(FileRead, OneByteAboveTheCapIsRefused) {
    const fs::path path = tempFile("above_cap", kMiB + 1);
    auto bytes = readFileCapped(path, kMiB);
    ASSERT_FALSE(bytes);
    EXPECT_EQ(bytes.error().code, ExitCode::BadInput);
    EXPECT_EQ(bytes.error().message, path.string() + ": file is larger than the limit of 1 MiB");
    fs::remove(path);
}

TEST(FileRead, AnEndlessFileStopsAtTheCap) {
    // /dev/zero reports no size and never ends: reading stops one chunk past the cap.
    auto bytes = readFileCapped("/dev/zero", kMiB);
    ASSERT_FALSE(bytes);
    EXPECT_EQ(bytes.error().message, "/dev/zero: file is larger than the limit of 1 MiB");
}

TEST(FileRead, AFolderIsNotAFile) {
    auto bytes = readFileCapped(fs::temp_directory_path(), kMiB);
    ASSERT_FALSE(bytes);
    EXPECT_NE(bytes.error().message.find("is a directory"), std::string::npos)
        << bytes.error().message;
}

}  // namespace
}  // namespace gbr
