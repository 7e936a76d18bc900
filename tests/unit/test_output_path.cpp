// checkOutputPath (engine/util/atomic_file.h): a bad output path is found before any work,
// with a message for each cause that names the path, and nothing is left behind.
#include "util/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace gbr {
namespace {

namespace fs = std::filesystem;

class OutputPath : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("gbr_test_output_path_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // The error's message, checked to be a Runtime error that starts with the path.
    std::string refusal(const fs::path& path) {
        auto checked = checkOutputPath(path);
        if (checked) return "(accepted)";
        EXPECT_EQ(checked.error().code, ExitCode::Runtime);
        EXPECT_EQ(checked.error().message.rfind(path.string() + ": cannot write the output here: ", 0), 0u)
            << checked.error().message;
        return checked.error().message;
    }
    std::size_t entries() const {
        return std::size_t(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}));
    }
    fs::path dir_;
};

TEST_F(OutputPath, AWritableFolderIsAcceptedAndKeepsNoProbe) {
    EXPECT_TRUE(checkOutputPath(dir_ / "new.png"));
    std::ofstream(dir_ / "old.png") << "old";
    EXPECT_TRUE(checkOutputPath(dir_ / "old.png"));  // replacing an existing output is fine
    EXPECT_EQ(entries(), 1u);                         // only old.png: the probe is gone
}

TEST_F(OutputPath, EachCauseHasItsOwnMessage) {
    fs::create_directories(dir_ / "folder.png");
    std::ofstream(dir_ / "file") << "x";
    EXPECT_NE(refusal(dir_ / "folder.png").find("it is a folder"), std::string::npos);
    EXPECT_NE(refusal(dir_ / "missing" / "x.png").find("the folder " + (dir_ / "missing").string() + " does not exist"),
              std::string::npos);
    EXPECT_NE(refusal(dir_ / "file" / "x.png").find((dir_ / "file").string() + " is not a folder"),
              std::string::npos);
    // /proc exists but takes no new files; the kernel answers ENOENT, which must not read as
    // "No such file or directory" (the folder is there).
    const std::string proc = refusal("/proc/x.png");
    EXPECT_NE(proc.find("the folder /proc does not accept new files"), std::string::npos) << proc;
    EXPECT_EQ(proc.find("No such file"), std::string::npos) << proc;
    EXPECT_NE(refusal("/dev/null").find("not a regular file"), std::string::npos);
    EXPECT_EQ(checkOutputPath("").error().message, "the output path is empty");
}

TEST_F(OutputPath, ARelativeNameMeansTheCurrentFolder) {
    const fs::path before = fs::current_path();
    fs::current_path(dir_);
    EXPECT_TRUE(checkOutputPath("plain.exr"));
    fs::current_path(before);
    EXPECT_EQ(entries(), 0u);
}

TEST_F(OutputPath, AFolderWithoutWritePermissionIsRefusedUnlessRoot) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders; /proc covers the refusal";
    fs::create_directories(dir_ / "locked");
    fs::permissions(dir_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_NE(refusal(dir_ / "locked" / "x.png").find("no permission"), std::string::npos);
    fs::permissions(dir_ / "locked", fs::perms::owner_all);
}

}  // namespace
}  // namespace gbr
