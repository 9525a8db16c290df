#include "atomic_paths.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace articula::detail {
namespace {

// Bytes of the target's name kept in the temporary name: ".<200>.tmp.<10>.<10>" is at most
// 227 bytes, below NAME_MAX (255) whatever the target's name.
constexpr std::size_t kTempBaseBytes = 200;

std::string tempBase(const std::string& base) {
    if (base.size() <= kTempBaseBytes) return base;
    std::size_t cut = kTempBaseBytes;
    // Do not split a UTF-8 sequence: back up to the start of a character.
    while (cut > 0 && (static_cast<unsigned char>(base[cut]) & 0xC0) == 0x80) --cut;
    return base.substr(0, cut);
}

bool allDigits(const char* p, const char* end) {
    if (p == end) return false;
    for (; p < end; ++p)
        if (*p < '0' || *p > '9') return false;
    return true;
}

// ".<name>.tmp.<pid>.<n>": the pid, else 0.
pid_t tempOwner(const char* name) {
    if (name[0] != '.') return 0;
    const char* tmp = std::strstr(name + 1, ".tmp.");
    if (tmp == nullptr || tmp == name + 1) return 0;
    for (const char* next; (next = std::strstr(tmp + 1, ".tmp.")) != nullptr;) tmp = next;
    const char* pid = tmp + 5;
    const char* dot = std::strchr(pid, '.');
    if (dot == nullptr || dot - pid > 9 || !allDigits(pid, dot) ||
        !allDigits(dot + 1, dot + std::strlen(dot)))
        return 0;
    return static_cast<pid_t>(std::atol(std::string(pid, dot).c_str()));
}

// The temporary files of processes that no longer exist (a kill -9 or a power cut during an
// earlier write) in each directory written to, found by one scan of the directory per
// process: a sequence of 10,000 PNG frames must not rescan it for every frame.
std::mutex staleMutex;
std::map<std::string, std::vector<std::string>> staleByDirectory;

std::vector<std::string> scanStaleTemps(const std::string& dir) {
    std::vector<std::string> stale;
    DIR* d = ::opendir(dir.c_str());
    if (d == nullptr) return stale;
    const pid_t self = ::getpid();
    // Untouched for a minute too: a process of another PID namespace (a container sharing
    // the directory) looks dead from here while it writes.
    const time_t cutoff = ::time(nullptr) - 60;
    while (const dirent* e = ::readdir(d)) {
        const pid_t owner = tempOwner(e->d_name);
        // kill() says EPERM for another user's live process: left alone, as live ones are.
        if (owner <= 0 || owner == self || ::kill(owner, 0) == 0 || errno != ESRCH) continue;
        struct stat st {};
        if (::fstatat(::dirfd(d), e->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
            S_ISREG(st.st_mode) && st.st_mtime < cutoff)
            stale.emplace_back(e->d_name);
    }
    ::closedir(d);
    return stale;
}

// Removes the stale temporary files of this target (best effort: errors are ignored).
void sweepStaleTemps(const std::string& dir, const std::string& prefix) {
    const std::lock_guard<std::mutex> lock(staleMutex);
    auto it = staleByDirectory.find(dir);
    if (it == staleByDirectory.end()) it = staleByDirectory.emplace(dir, scanStaleTemps(dir)).first;
    auto& stale = it->second;
    for (auto name = stale.begin(); name != stale.end();) {
        // prefix is ".<base>.tmp.": the rest must be "<pid>.<n>" (not a longer name's).
        const bool mine =
            name->size() > prefix.size() && name->compare(0, prefix.size(), prefix) == 0;
        const char* rest = mine ? name->c_str() + prefix.size() : "";
        const char* dot = std::strchr(rest, '.');
        if (mine && dot != nullptr && allDigits(rest, dot) &&
            allDigits(dot + 1, dot + std::strlen(dot))) {
            ::unlink((dir + "/" + *name).c_str());
            name = stale.erase(name);
        } else {
            ++name;
        }
    }
}

// /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N: the descriptor N, or -1.
int namedDescriptor(const std::string& path) {
    if (path == "/dev/stdout") return 1;
    if (path == "/dev/stderr") return 2;
    for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        const std::size_t n = std::strlen(prefix);
        if (path.compare(0, n, prefix) == 0 && path.size() > n && path.size() - n < 8 &&
            allDigits(path.c_str() + n, path.c_str() + path.size()))
            return std::atoi(path.c_str() + n);
    }
    return -1;
}

}  // namespace

void failWrite(const std::string& shown, const std::string& step, int err) {
    std::string message = "cannot write " + shown + ": ";
    if (!step.empty()) message += step + ": ";
    throw std::runtime_error(message + std::strerror(err));
}

std::string resolveTarget(const std::string& path) {
    struct stat st {};
    if (namedDescriptor(path) >= 0) return path;  // not /proc/self/fd/1 -> pipe:[123]
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
    char buf[PATH_MAX];
    if (::realpath(path.c_str(), buf) == nullptr) return path;  // dangling: replace the link
    return buf;
}

std::string directoryOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

std::string baseOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

WritePlan planWrite(const std::string& target, const std::string& shown) {
    WritePlan plan;
    if (namedDescriptor(target) >= 0) {
        plan.direct = true;
        return plan;
    }
    if (::stat(target.c_str(), &plan.target) != 0) {
        if (errno != ENOENT) failWrite(shown, "", errno);
        return plan;  // a new file
    }
    if (S_ISDIR(plan.target.st_mode)) failWrite(shown, "", EISDIR);
    if (!S_ISREG(plan.target.st_mode)) {
        plan.direct = true;
        return plan;
    }
    plan.exists = true;
    // Replacing only needs the directory to be writable; the shell's `>` needs the file to be:
    // a read-only file, or another user's file in a shared directory, is refused.
    if (::faccessat(AT_FDCWD, target.c_str(), W_OK, AT_EACCESS) != 0) failWrite(shown, "", errno);
    return plan;
}

int openDirect(const std::string& target, const std::string& shown) {
    const int named = namedDescriptor(target);
    const int fd = named >= 0 ? ::fcntl(named, F_DUPFD_CLOEXEC, 3)
                              : ::open(target.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) failWrite(shown, "", errno);
    return fd;
}

int createTemp(const std::string& target, const std::string& shown, std::string& tempPath) {
    static std::atomic<unsigned> counter{0};
    const std::string dir = directoryOf(target);
    const std::string prefix = "." + tempBase(baseOf(target)) + ".tmp.";
    sweepStaleTemps(dir, prefix);
    for (int attempt = 0; attempt < 100; ++attempt) {
        tempPath = (dir == "/" ? "" : dir) + "/" + prefix + std::to_string(::getpid()) + "." +
                   std::to_string(counter++);
        const int fd = ::open(tempPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) return fd;
        if (errno != EEXIST) failWrite(shown, "creating a temporary file in " + dir, errno);
    }
    failWrite(shown, "creating a temporary file in " + dir, EEXIST);
}

void copyOwnerAndMode(int fd, const struct stat& target, const std::string& shown) {
    // Only root may give a file away; others keep at least the group where they belong to it
    // (a shared project directory). Otherwise the new file is theirs, as with any editor.
    if (::geteuid() == 0) {
        if (::fchown(fd, target.st_uid, target.st_gid) != 0 && errno != EPERM)
            failWrite(shown, "copying the owner", errno);
    } else if (target.st_gid != ::getegid()) {
        (void)!::fchown(fd, static_cast<uid_t>(-1), target.st_gid);
    }
    // After fchown, which clears set-user-ID bits.
    if (::fchmod(fd, target.st_mode & 07777) != 0)
        failWrite(shown, "copying the permissions", errno);
}

void syncDirectory(const std::string& dir, const std::string& shown) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) failWrite(shown, "opening the directory " + dir, errno);
    // Some file systems cannot fsync a directory (EINVAL); the rename is done regardless.
    if (::fsync(fd) != 0 && errno != EINVAL) {
        const int err = errno;
        ::close(fd);
        failWrite(shown, "fsync of the directory " + dir, err);
    }
    ::close(fd);
}

}  // namespace articula::detail
