#pragma once
// Atomic file replacement: a reader (or a crash) sees either the old file or the new one,
// never a half-written file.
#include <functional>
#include <string>
#include <string_view>

namespace articula {

// Writes `bytes` to `path` atomically: a temporary file in the same directory is written,
// fsync'ed, renamed over `path`, and the directory is fsync'ed so the rename is durable.
// A symbolic link at `path` is followed (its target is replaced, the link kept).
// - Refused where the shell's `>` would be: a directory, or an existing file we may not write
//   ("cannot write f.json: Permission denied"), though the directory would allow the rename.
// - The new file keeps the old one's permission bits and, when running as root, its owner and
//   group; a new file gets 0666 minus the umask.
// - A hard link is broken: `path` names the new file, the other names keep the old content.
//   That is the price of atomicity (writing in place would show the other names a
//   half-written file after a crash or a full disk).
// - A target that is not a regular file (/dev/null, /dev/full, a FIFO, /dev/stdout,
//   /dev/fd/N) is written directly, never replaced: no atomicity is possible or needed there.
// - The temporary file is ".<name>.tmp.<pid>.<n>" (the name cut to 200 bytes, so any name up
//   to NAME_MAX works); it is removed on SIGINT/SIGTERM (pending_temp_files.hpp), and ones
//   left by dead processes (kill -9) and untouched for a minute are removed by the next write
//   next to the same target.
// Throws std::runtime_error "cannot write <path>: <step>: <strerror>", e.g. "cannot write
// lib.json: creating a temporary file in /ro: Read-only file system",
// and removes the temporary file; the old file is then untouched.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// For an output made complete in a temporary file and then renamed into place by another
// program (a video from ffmpeg, which needs to seek): throws std::runtime_error "cannot write
// <path>: <why>" when `path` is a directory, not a regular file (a device, a FIFO: such an
// output cannot be streamed there), or a file the shell's `>` could not write.
void checkReplaceableFile(const std::string& path);

// For tests only: `hook(tempPath)` runs after the temporary file is written and fsync'ed and
// before the rename. A hook that throws simulates a crash at that point: the exception
// propagates (the temporary file is removed) and `path` keeps its old content. Pass an empty
// function to remove the hook. Not thread-safe with concurrent writes.
void setAtomicWriteFaultHookForTesting(std::function<void(const std::string& tempPath)> hook);

}  // namespace articula
