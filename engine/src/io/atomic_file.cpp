#include "articula/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "atomic_paths.hpp"

namespace articula {
namespace {

std::function<void(const std::string&)>& faultHook() {
    static std::function<void(const std::string&)> hook;
    return hook;
}

[[noreturn]] void fail(const std::string& path, const std::string& step, int err) {
    throw std::runtime_error("cannot write " + path + ": " + step + ": " + std::strerror(err));
}

using detail::baseOf;
using detail::directoryOf;
using detail::resolveTarget;

// Creates a fresh temporary file next to `target` (O_EXCL, retrying on name clashes).
int createTemp(const std::string& target, const std::string& shownPath, std::string& tempPath) {
    static std::atomic<unsigned> counter{0};
    const std::string dir = directoryOf(target);
    for (int attempt = 0; attempt < 100; ++attempt) {
        tempPath = dir + "/." + baseOf(target) + ".tmp." + std::to_string(::getpid()) + "." +
                   std::to_string(counter++);
        const int fd = ::open(tempPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) return fd;
        if (errno != EEXIST) fail(shownPath, "creating a temporary file in " + dir, errno);
    }
    fail(shownPath, "creating a temporary file in " + dir, EEXIST);
}

void writeAll(int fd, std::string_view bytes, const std::string& shownPath) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(shownPath, "write", errno);
        }
        done += static_cast<std::size_t>(n);
    }
}

void syncDirectory(const std::string& dir, const std::string& shownPath) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) fail(shownPath, "opening the directory " + dir, errno);
    // Some file systems cannot fsync a directory (EINVAL); the rename is done regardless.
    if (::fsync(fd) != 0 && errno != EINVAL) {
        const int err = errno;
        ::close(fd);
        fail(shownPath, "fsync of the directory " + dir, err);
    }
    ::close(fd);
}

}  // namespace

void setAtomicWriteFaultHookForTesting(std::function<void(const std::string&)> hook) {
    faultHook() = std::move(hook);
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    if (path.empty()) throw std::runtime_error("cannot write a file with an empty name");
    const std::string target = resolveTarget(path);
    std::string temp;
    int fd = createTemp(target, path, temp);
    try {
        struct stat st {};
        if (::stat(target.c_str(), &st) == 0 && ::fchmod(fd, st.st_mode & 07777) != 0)
            fail(path, "copying the permissions", errno);
        writeAll(fd, bytes, path);
        if (::fsync(fd) != 0) fail(path, "fsync", errno);
        const int closed = ::close(fd);
        fd = -1;
        if (closed != 0) fail(path, "close", errno);
        if (faultHook()) faultHook()(temp);
        if (::rename(temp.c_str(), target.c_str()) != 0) fail(path, "rename", errno);
    } catch (...) {
        if (fd >= 0) ::close(fd);
        ::unlink(temp.c_str());
        throw;
    }
    syncDirectory(directoryOf(target), path);
}

}  // namespace articula
