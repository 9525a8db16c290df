#include "articula/io/atomic_output_stream.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_files.hpp"

namespace articula {
namespace {

namespace fs = std::filesystem;

using test::readFile;

class AtomicOutputStreamTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("articula-atomic-stream-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
    }
    fs::path dir_;
};

TEST_F(AtomicOutputStreamTest, CommitReplacesTheFileWithEverythingWritten) {
    const fs::path target = dir_ / "track.json";
    std::ofstream(target) << "old";
    ::chmod(target.c_str(), 0640);
    {
        AtomicOutputStream out(target.string());
        for (int k = 0; k < 100000; ++k) out << k << '\n';  // well past the 64 KiB buffer
        EXPECT_EQ(readFile(target), "old");                 // untouched until commit
        out.commit();
    }
    std::string expected;
    for (int k = 0; k < 100000; ++k) expected += std::to_string(k) + "\n";
    EXPECT_EQ(readFile(target), expected);
    EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(entries(), 1u);  // no temporary file left
}

TEST_F(AtomicOutputStreamTest, WithoutCommitTheOldFileStaysAndTheTempGoes) {
    const fs::path target = dir_ / "track.csv";
    std::ofstream(target) << "old";
    {
        AtomicOutputStream out(target.string());
        out << std::string(200000, 'x');
        EXPECT_EQ(entries(), 2u);
    }  // e.g. an exception while writing
    EXPECT_EQ(readFile(target), "old");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicOutputStreamTest, ErrorsNameThePathAndTheStep) {
    const std::string missing = (dir_ / "no-such-dir" / "t.json").string();
    try {
        AtomicOutputStream out(missing);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot write " + missing + ": creating a temporary file in " +
                      (dir_ / "no-such-dir").string() + ": No such file or directory");
    }
    {
        // A directory is in the way: refused when the stream is opened, as `>` refuses it.
        const fs::path asDir = dir_ / "is-a-directory";
        fs::create_directory(asDir);
        try {
            AtomicOutputStream out(asDir.string());
            FAIL();
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(std::string(e.what()), "cannot write " + asDir.string() + ": Is a directory");
        }
        EXPECT_TRUE(fs::is_directory(asDir));
        EXPECT_EQ(entries(), 1u);
    }
}

}  // namespace
}  // namespace articula
