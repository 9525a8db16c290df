// Atomic saves: the old file survives a crash between write and rename.
#include "articula/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "articula/library/library_io.hpp"
#include "library_test_support.hpp"
#include "test_files.hpp"

namespace articula {
namespace {

namespace fs = std::filesystem;

using test::readFile;

class AtomicFile : public test::ScratchDirTest {
  protected:
    void TearDown() override {
        setAtomicWriteFaultHookForTesting({});
        fs::permissions(dir_, fs::perms::owner_all);  // a test denies writes
        ScratchDirTest::TearDown();
    }
    std::size_t entries() const { return names().size(); }
};

TEST_F(AtomicFile, WritesAndReplaces) {
    const std::string path = dir_ + "/out.txt";
    writeFileAtomically(path, "first");
    EXPECT_EQ(readFile(path), "first");
    writeFileAtomically(path, std::string("second\0with nul", 15));
    EXPECT_EQ(readFile(path), std::string("second\0with nul", 15));
    EXPECT_EQ(entries(), 1u);  // no temporary left behind
}

TEST_F(AtomicFile, CrashBetweenWriteAndRenameLeavesTheOldFile) {
    const std::string path = dir_ + "/lib.json";
    const PoseLibrary oldLib = test::makeTestLibrary();
    saveLibrary(oldLib, path);
    const std::string before = readFile(path);
    std::string seenTemp;
    setAtomicWriteFaultHookForTesting([&](const std::string& temp) {
        seenTemp = temp;
        // The new bytes are complete and on disk before the rename.
        EXPECT_NE(readFile(temp), before);
        EXPECT_EQ(fs::path(temp).parent_path(), fs::path(path).parent_path());
        throw std::runtime_error("simulated crash");
    });
    PoseLibrary newLib = oldLib;
    newLib.name = "changed";
    EXPECT_THROW(saveLibrary(newLib, path), std::runtime_error);
    EXPECT_FALSE(seenTemp.empty());
    EXPECT_EQ(readFile(path), before);
    EXPECT_TRUE(loadLibrary(path).ok());
    EXPECT_FALSE(fs::exists(seenTemp));
    setAtomicWriteFaultHookForTesting({});
    saveLibrary(newLib, path);
    EXPECT_EQ(loadLibrary(path).library->name, "changed");
}

std::string messageOf(const std::string& path) {
    try {
        writeFileAtomically(path, "data");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST_F(AtomicFile, FailureNamesThePathTheStepAndTheReason) {
    const std::string missing = dir_ + "/missing/x.json";
    EXPECT_EQ(messageOf(missing), "cannot write " + missing + ": creating a temporary file in " +
                                      dir_ + "/missing: No such file or directory");
    // A directory is in the way: refused before any temporary file is made, as `>` is.
    const std::string blocked = dir_ + "/blocked";
    fs::create_directories(blocked + "/inside");
    EXPECT_EQ(messageOf(blocked), "cannot write " + blocked + ": Is a directory");
    EXPECT_EQ(entries(), 1u);
    EXPECT_TRUE(fs::is_directory(blocked + "/inside"));
}

TEST_F(AtomicFile, ReadOnlyDirectoryIsRefused) {
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
    if (::access(dir_.c_str(), W_OK) == 0) GTEST_SKIP() << "running as root: cannot deny writes";
    const std::string path = dir_ + "/x.json";
    EXPECT_EQ(messageOf(path), "cannot write " + path + ": creating a temporary file in " + dir_ +
                                   ": Permission denied");
}

TEST_F(AtomicFile, KeepsPermissionsAndFollowsSymlinks) {
    const std::string target = dir_ + "/real.json", link = dir_ + "/link.json";
    writeFileAtomically(target, "one");
    ::chmod(target.c_str(), 0640);
    fs::create_symlink(target, link);
    writeFileAtomically(link, "two");
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(readFile(target), "two");
    struct stat st {};
    ASSERT_EQ(::stat(target.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
}

}  // namespace
}  // namespace articula
