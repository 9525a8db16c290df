#include "articula/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include "articula/io/pending_temp_files.hpp"
#include "atomic_paths.hpp"

namespace articula {
namespace {

std::function<void(const std::string&)>& faultHook() {
    static std::function<void(const std::string&)> hook;
    return hook;
}

using detail::failWrite;

void writeAll(int fd, std::string_view bytes, const std::string& shownPath) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            failWrite(shownPath, "write", errno);
        }
        done += static_cast<std::size_t>(n);
    }
}

// A device, FIFO or /dev/stdout: written in place, like the shell's `>`.
void writeDirectly(const std::string& target, const std::string& path, std::string_view bytes) {
    const int fd = detail::openDirect(target, path);
    try {
        writeAll(fd, bytes, path);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) failWrite(path, "close", errno);
}

}  // namespace

void setAtomicWriteFaultHookForTesting(std::function<void(const std::string&)> hook) {
    faultHook() = std::move(hook);
}

void checkReplaceableFile(const std::string& path) {
    const detail::WritePlan plan = detail::planWrite(detail::resolveTarget(path), path);
    if (plan.direct)
        throw std::runtime_error("cannot write " + path +
                                 ": not a regular file (this output is written to a temporary "
                                 "file and moved into place; write to a file instead)");
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    if (path.empty()) throw std::runtime_error("cannot write a file with an empty name");
    const std::string target = detail::resolveTarget(path);
    const detail::WritePlan plan = detail::planWrite(target, path);
    if (plan.direct) return writeDirectly(target, path, bytes);
    std::string temp;
    int fd = detail::createTemp(target, path, temp);
    const PendingTempFile pending(temp);
    try {
        if (plan.exists) detail::copyOwnerAndMode(fd, plan.target, path);
        writeAll(fd, bytes, path);
        if (::fsync(fd) != 0) failWrite(path, "fsync", errno);
        const int closed = ::close(fd);
        fd = -1;
        if (closed != 0) failWrite(path, "close", errno);
        if (faultHook()) faultHook()(temp);
        if (::rename(temp.c_str(), target.c_str()) != 0) failWrite(path, "rename", errno);
    } catch (...) {
        if (fd >= 0) ::close(fd);
        ::unlink(temp.c_str());
        throw;
    }
    detail::syncDirectory(detail::directoryOf(target), path);
}

}  // namespace articula
