#include "assimp_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>
#include <vector>

#include "articula/character/assimp_mesh.hpp"
#include "articula/character/assimp_reply.hpp"
#include "articula/character/character_mesh.hpp"

extern char** environ;

namespace articula::character {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kReaderName = "articula-assimp-reader";

bool isExecutableFile(const std::string& path) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

std::string seconds(std::chrono::milliseconds t) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", double(t.count()) / 1000.0);
    return text;
}

// "signal 11, SIGSEGV"
std::string signalName(int sig) {
    std::string name = "signal " + std::to_string(sig);
    if (const char* abbrev = ::sigabbrev_np(sig)) name += std::string(", SIG") + abbrev;
    return name;
}

// Closes a descriptor once.
struct Descriptor {
    int fd = -1;
    ~Descriptor() { reset(); }
    void reset() {
        if (fd >= 0) ::close(fd);
        fd = -1;
    }
};

// The child, killed and waited for by its pid unless it has been waited for already.
struct Child {
    pid_t pid = -1;
    ~Child() {
        if (pid > 0) {
            ::kill(pid, SIGKILL);
            int status = 0;
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
        }
    }
    // Its wait status, waiting until `deadline`; false if it is still running then.
    bool wait(Clock::time_point deadline, int& status) {
        auto pause = std::chrono::milliseconds(1);
        for (;;) {
            const pid_t r = ::waitpid(pid, &status, WNOHANG);
            if (r == pid) {
                pid = -1;
                return true;
            }
            if (r < 0 && errno != EINTR) {  // not ours to wait for (SIGCHLD ignored): gone
                pid = -1;
                status = 0;
                return true;
            }
            if (Clock::now() >= deadline) return false;
            std::this_thread::sleep_for(pause);
            pause = std::min(pause * 2, std::chrono::milliseconds(50));
        }
    }
    void kill() {
        ::kill(pid, SIGKILL);
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        pid = -1;
    }
};

}  // namespace

std::string findAssimpReader(std::string& looked) {
    if (const char* env = std::getenv("ARTICULA_ASSIMP_READER"); env != nullptr && *env != '\0')
        return env;  // as the user says; a wrong one is said when it cannot be run
    std::vector<std::string> candidates;
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back((self.parent_path() / kReaderName).string());
        candidates.push_back(
            (self.parent_path().parent_path() / "libexec" / "articula" / kReaderName).string());
    }
#ifdef ARTICULA_ASSIMP_READER_BUILD_PATH
    candidates.push_back(ARTICULA_ASSIMP_READER_BUILD_PATH);
#endif
    looked.clear();
    for (const std::string& c : candidates) {
        if (isExecutableFile(c)) return c;
        looked += (looked.empty() ? "" : ", ") + c;
    }
    return {};
}

std::string runAssimpReader(const std::string& path, const std::string& reader,
                            std::chrono::milliseconds timeout,
                            const std::function<bool()>& keepGoing) {
    const Clock::time_point deadline = Clock::now() + timeout;
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw CharacterError(
            path + ": cannot read it: no pipe for the Assimp reader: " + std::strerror(errno));
    Descriptor readEnd{fds[0]}, writeEnd{fds[1]};

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, writeEnd.fd, 1);
    posix_spawn_file_actions_addclosefrom_np(&actions, 3);
    // Whatever this thread blocks or this process ignores, the child starts with defaults.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none, all;
    sigemptyset(&none);
    sigfillset(&all);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &all);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::string readerArg = reader, pathArg = path;
    char* argv[] = {readerArg.data(), pathArg.data(), nullptr};
    Child child;
    const int rc = ::posix_spawn(&child.pid, reader.c_str(), &actions, &attributes, argv, environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    writeEnd.reset();  // the child's copy is its only one: its exit is our end of file
    if (rc != 0) {
        child.pid = -1;
        throw CharacterError(path + ": cannot read it: cannot run the Assimp reader " + reader +
                             ": " + std::strerror(rc));
    }

    std::string reply;
    std::vector<char> buffer(1 << 16);
    bool late = false, tooLong = false;
    for (;;) {
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
        if (left.count() <= 0) {
            late = true;
            break;
        }
        if (keepGoing && !keepGoing()) {
            readEnd.reset();
            child.kill();
            throw AssimpReadCancelled();
        }
        pollfd ready{readEnd.fd, POLLIN, 0};
        const int r = ::poll(&ready, 1, int(std::min<long long>(left.count() + 1, 100)));
        if (r < 0 && errno != EINTR)
            throw CharacterError(
                path + ": cannot read it: waiting for the Assimp reader: " + std::strerror(errno));
        if (r <= 0) continue;
        const ssize_t n = ::read(readEnd.fd, buffer.data(), buffer.size());
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n < 0)
            throw CharacterError(path + ": cannot read it: reading the Assimp reader's reply: " +
                                 std::strerror(errno));
        if (n == 0) break;
        if (reply.size() + std::size_t(n) > kMaxAssimpReplyBytes) {
            tooLong = true;
            break;
        }
        reply.append(buffer.data(), std::size_t(n));
    }
    readEnd.reset();
    int status = 0;
    if (late || tooLong || !child.wait(deadline, status)) {
        child.kill();
        if (tooLong)
            throw CharacterError(path + ": the Assimp reader's reply is longer than the " +
                                 std::to_string(kMaxAssimpReplyBytes) +
                                 " bytes the limits allow (stopped)");
        throw CharacterError(path + ": Assimp did not finish reading it in " + seconds(timeout) +
                             " (stopped)");
    }
    if (WIFSIGNALED(status))
        throw CharacterError(path + ": Assimp crashed reading it (" + signalName(WTERMSIG(status)) +
                             "): the file is damaged, or made in a way Debian's Assimp cannot "
                             "read; export it again, or as glTF");
    if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
        throw CharacterError(path + ": the Assimp reader failed (exit " +
                             std::to_string(WEXITSTATUS(status)) + ")");
    return reply;
}

}  // namespace articula::character
