// A file another program writes (ffmpeg's video) and that then replaces the target
// (replacement_file.hpp): it follows the atomic writers' rules. It used to be
// ".<stem>.partial-<pid>.<ext>", which was not shortened (a 250-byte name failed), not swept
// after a kill -9, and its rename dropped the replaced file's mode.
#include "articula/io/replacement_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_files.hpp"

namespace articula {
namespace {

namespace fs = std::filesystem;

class ReplacementFileTest : public test::ScratchDirTest {};

using test::readFile;

TEST_F(ReplacementFileTest, TheTemporaryFileIsTheAtomicWritersKindAndReplacesKeepingTheMode) {
    const std::string target = dir_ + "/talk.mp4";
    std::ofstream(target) << "old video";
    ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
    ReplacementFile file(target);
    const std::string name = fs::path(file.path()).filename();
    EXPECT_EQ(name.rfind(".talk.mp4.tmp." + std::to_string(::getpid()) + ".", 0), 0u) << name;
    EXPECT_EQ(fs::path(file.path()).parent_path(), fs::path(dir_));
    std::ofstream(file.path(), std::ios::trunc) << "new video";  // what ffmpeg does
    file.commit();
    EXPECT_EQ(readFile(target), "new video");
    struct stat st {};
    ASSERT_EQ(::stat(target.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(names(), (std::vector<std::string>{"talk.mp4"}));
}

TEST_F(ReplacementFileTest, ANameOfTwoHundredFiftyBytesWorks) {
    const std::string target = dir_ + "/" + std::string(246, 'v') + ".mp4";
    ReplacementFile file(target);
    EXPECT_LE(fs::path(file.path()).filename().string().size(), 255u);
    std::ofstream(file.path(), std::ios::trunc) << "video";
    file.commit();
    EXPECT_EQ(readFile(target), "video");
}

TEST_F(ReplacementFileTest, NotCommittedLeavesNothingAndTheOldFileIntact) {
    const std::string target = dir_ + "/talk.mp4";
    std::ofstream(target) << "old video";
    {
        ReplacementFile file(target);
        std::ofstream(file.path(), std::ios::trunc) << "half a vid";
    }
    EXPECT_EQ(readFile(target), "old video");
    EXPECT_EQ(names(), (std::vector<std::string>{"talk.mp4"}));
}

TEST_F(ReplacementFileTest, AKilledWritersFileIsSweptByTheNextOne) {
    const pid_t child = ::fork();
    if (child == 0) {  // made the temporary file, then "killed" before committing
        ReplacementFile file(dir_ + "/talk.mp4");
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_EQ(names().size(), 1u);
    const std::string stale = dir_ + "/" + names()[0];
    fs::last_write_time(stale, fs::file_time_type::clock::now() - std::chrono::minutes(2));
    ReplacementFile next(dir_ + "/talk.mp4");
    EXPECT_FALSE(fs::exists(stale));
}

TEST_F(ReplacementFileTest, TargetsThatCannotBeReplacedAreRefusedNamingThem) {
    fs::create_directories(dir_ + "/sub.mp4");
    for (const std::string& target :
         {dir_ + "/sub.mp4", std::string("/dev/null"), dir_ + "/missing/x.mp4"}) {
        try {
            ReplacementFile file(target);
            ADD_FAILURE() << target << " accepted";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("cannot write " + target), std::string::npos)
                << e.what();
        }
    }
}

}  // namespace
}  // namespace articula
