// What the atomic writers do with targets that are not plain files to replace (issue 13):
// FIFOs and devices are written directly, the owner and mode of a replaced file are kept, a
// 250-byte name works, the stale temporary files of dead processes are swept, and a signal
// removes a pending temporary file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "articula/io/atomic_file.hpp"
#include "articula/io/atomic_output_stream.hpp"
#include "articula/io/pending_temp_files.hpp"
#include "test_files.hpp"

namespace articula {
namespace {

namespace fs = std::filesystem;

using test::readFile;

class AtomicWriteTargets : public test::ScratchDirTest {};

// What a reader holding `fd` open (non-blocking) has received.
std::string drain(int fd) {
    std::string out;
    char buf[256];
    ssize_t n;
    while ((n = ::read(fd, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
    return out;
}

// A reader on a FIFO gets the bytes; the FIFO stays a FIFO (it used to be replaced). The
// reader opens first, without blocking, so a writer that replaces the FIFO fails the test
// instead of hanging it.
TEST_F(AtomicWriteTargets, FifoIsWrittenIntoNotReplaced) {
    const std::string fifo = dir_ + "/pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    writeFileAtomically(fifo, "through the pipe");
    EXPECT_EQ(drain(reader), "through the pipe");
    struct stat st {};
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    {
        AtomicOutputStream out(fifo);
        out << "streamed";
        out.commit();
    }
    EXPECT_EQ(drain(reader), "streamed");
    ::close(reader);
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    EXPECT_EQ(names(), std::vector<std::string>{"pipe"});
}

// A full device reports the failure instead of being replaced by a regular file. The node is
// made here (as root) so that a regression cannot replace the machine's /dev/full.
TEST_F(AtomicWriteTargets, FullDeviceFailsAndStaysADevice) {
    const std::string full = dir_ + "/full";
    if (::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
        GTEST_SKIP() << "cannot make a device node here (needs root): " << std::strerror(errno);
    try {
        writeFileAtomically(full, "x");
        ADD_FAILURE() << "writing to a full device succeeded";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot write " + full + ": write: No space left on device");
    }
    {
        AtomicOutputStream out(full);
        out << std::string(1 << 17, 'x');
        EXPECT_THROW(out.commit(), std::runtime_error);
    }
    struct stat st {};
    ASSERT_EQ(::lstat(full.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    EXPECT_EQ(names(), std::vector<std::string>{"full"});
}

TEST_F(AtomicWriteTargets, DirectoryIsRefused) {
    fs::create_directories(dir_ + "/sub");
    try {
        writeFileAtomically(dir_ + "/sub", "x");
        ADD_FAILURE() << "wrote over a directory";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + dir_ + "/sub: Is a directory");
    }
    EXPECT_THROW(checkReplaceableFile(dir_ + "/sub"), std::runtime_error);
}

// NAME_MAX is 255 bytes: ".NAME.tmp.PID.N" of a 250-byte name used to be too long.
TEST_F(AtomicWriteTargets, LongNamesWork) {
    // 2-byte characters, so the temporary name's cut must fall between characters.
    std::string name;
    while (name.size() < 244) name += "ж";
    name += "x.json";  // 250 bytes
    ASSERT_EQ(name.size(), 250u);
    writeFileAtomically(dir_ + "/" + name, "long");
    EXPECT_EQ(readFile(dir_ + "/" + name), "long");
    {
        AtomicOutputStream out(dir_ + "/" + name);
        out << "longer";
        out.commit();
    }
    EXPECT_EQ(readFile(dir_ + "/" + name), "longer");
    EXPECT_EQ(names(), std::vector<std::string>{name});
}

TEST_F(AtomicWriteTargets, ModeAndOwnerAreKept) {
    const std::string path = dir_ + "/kept.json";
    writeFileAtomically(path, "one");
    ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
    const bool root = ::geteuid() == 0;
    if (root) {
        ASSERT_EQ(::chown(path.c_str(), 65534, 65534), 0);
    }
    writeFileAtomically(path, "two");
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    if (root) {
        EXPECT_EQ(st.st_uid, 65534u);
        EXPECT_EQ(st.st_gid, 65534u);
    }
    {
        AtomicOutputStream out(path);
        out << "three";
        out.commit();
    }
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    if (root) {
        EXPECT_EQ(st.st_uid, 65534u);
    }
    EXPECT_EQ(readFile(path), "three");
}

// Documented: a replace breaks a hard link; the other name keeps the old bytes, whole.
TEST_F(AtomicWriteTargets, HardLinkKeepsTheOldContent) {
    const std::string path = dir_ + "/a.json", other = dir_ + "/b.json";
    writeFileAtomically(path, "old");
    ASSERT_EQ(::link(path.c_str(), other.c_str()), 0);
    writeFileAtomically(path, "new");
    EXPECT_EQ(readFile(path), "new");
    EXPECT_EQ(readFile(other), "old");
}

pid_t deadPid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;  // reaped: no process has this id until it is reused
}

// A file last written two minutes ago.
void makeOld(const std::string& path) {
    std::ofstream(path) << "x";
    const auto old = fs::file_time_type::clock::now() - std::chrono::minutes(2);
    fs::last_write_time(path, old);
}

TEST_F(AtomicWriteTargets, StaleTemporaryFilesOfDeadProcessesAreSwept) {
    const std::string target = dir_ + "/track.json";
    const std::string dead = ".track.json.tmp." + std::to_string(deadPid()) + ".0";
    const std::string alive = ".track.json.tmp.1.0";  // pid 1 is running: left alone
    const std::string otherTarget = ".other.json.tmp." + std::to_string(deadPid()) + ".3";
    // A temporary file a dead process wrote to a moment ago is left alone (it may be a live
    // one of another PID namespace); one untouched for a minute goes.
    const std::string recent = ".track.json.tmp." + std::to_string(deadPid()) + ".1";
    std::ofstream(dir_ + "/" + recent) << "x";
    for (const std::string& n : {dead, alive, otherTarget}) makeOld(dir_ + "/" + n);
    writeFileAtomically(target, "fresh");
    EXPECT_EQ(names(), (std::vector<std::string>{otherTarget, alive, recent, "track.json"}));
    // The streamed writer sweeps too (a directory is scanned once a process: another one).
    const std::string sub = dir_ + "/sub";
    fs::create_directories(sub);
    makeOld(sub + "/" + dead);
    makeOld(sub + "/" + otherTarget);
    {
        AtomicOutputStream out(sub + "/track.json");
        out << "streamed";
        out.commit();
    }
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(sub)) left.push_back(e.path().filename());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{otherTarget, "track.json"}));
}

// A child process starts a streamed write, registers nothing else, and is stopped by SIGTERM:
// it dies of the signal (the status a shell reports as 143) and no temporary file remains.
TEST_F(AtomicWriteTargets, SignalRemovesThePendingTemporaryFile) {
    for (int sig : {SIGINT, SIGTERM}) {
        int ready[2];
        ASSERT_EQ(::pipe(ready), 0);
        const pid_t child = ::fork();
        if (child == 0) {
            ::signal(sig, SIG_DFL);
            removePendingTempFilesOnSignals();
            AtomicOutputStream out(dir_ + "/partial.json");
            out << "half";
            out.flush();
            (void)!::write(ready[1], "r", 1);
            for (;;) ::pause();
        }
        char c = 0;
        ASSERT_EQ(::read(ready[0], &c, 1), 1);
        EXPECT_EQ(names().size(), 1u);  // the temporary file
        ::kill(child, sig);
        int status = 0;
        ::waitpid(child, &status, 0);
        ::close(ready[0]);
        ::close(ready[1]);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
        EXPECT_EQ(names(), std::vector<std::string>{}) << "signal " << sig;
    }
}

}  // namespace
}  // namespace articula
