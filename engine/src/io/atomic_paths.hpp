#pragma once
// What the two atomic writers (atomic_file.cpp, atomic_output_stream.cpp) share: where the
// bytes go (a temporary file next to the target, or the target itself when it is not a
// regular file), the temporary file's name and the sweep of stale ones. Internal to the engine.
#include <sys/stat.h>

#include <string>

namespace articula::detail {

// The file a path names, following symbolic links so that saving through a link replaces
// the link's target instead of the link.
std::string resolveTarget(const std::string& path);
std::string directoryOf(const std::string& path);
std::string baseOf(const std::string& path);

// How a target is written. Replace: a temporary file renamed over it (a regular file, or
// none yet). Direct: opened and written in place, as the shell's `>` does (a character device
// such as /dev/null or /dev/full, a FIFO, a socket, /dev/stdout and /dev/fd/N).
struct WritePlan {
    bool direct = false;
    bool exists = false;    // Replace only: the target exists (its owner and mode are kept)
    struct stat target {};  // when it exists
};

// Throws std::runtime_error "cannot write <shown>: <why>" where the shell's `>` would be
// refused: a directory, or an existing file we may not write ("Permission denied").
WritePlan planWrite(const std::string& target, const std::string& shown);

// Opens a Direct target for writing (/dev/stdout, /dev/fd/N: a duplicate of that descriptor,
// as bash does, so an appending redirection of the shell is kept). Throws on failure.
int openDirect(const std::string& target, const std::string& shown);

// Creates a fresh temporary file for `target` (O_EXCL), registered nowhere yet, after
// sweeping the stale temporary files of dead processes next to it (untouched for a minute). The
// name is
// ".<base>.tmp.<pid>.<n>" with <base> cut to 200 bytes, so any name up to NAME_MAX works.
int createTemp(const std::string& target, const std::string& shown, std::string& tempPath);

// Gives the temporary file the replaced file's permission bits and, where we may (root),
// its owner and group. Throws on failure.
void copyOwnerAndMode(int fd, const struct stat& target, const std::string& shown);

// fsync of the target's directory, so a rename is durable.
void syncDirectory(const std::string& dir, const std::string& shown);

[[noreturn]] void failWrite(const std::string& shown, const std::string& step, int err);

}  // namespace articula::detail
