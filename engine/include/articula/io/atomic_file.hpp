#pragma once
// Atomic file replacement: a reader (or a crash) sees either the old file or the new one,
// never a half-written file.
#include <functional>
#include <string>
#include <string_view>

namespace articula {

// Writes `bytes` to `path` atomically: a temporary file in the same directory is written,
// fsync'ed, renamed over `path`, and the directory is fsync'ed so the rename is durable.
// A symbolic link at `path` is followed (its target is replaced, the link kept). The new
// file keeps the old one's permission bits, or gets 0666 minus the umask when it is new.
// Throws std::runtime_error "cannot write <path>: <step>: <strerror>", e.g. "cannot write
// lib.json: creating a temporary file in /ro: Read-only file system",
// and removes the temporary file; the old file is then untouched.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// For tests only: `hook(tempPath)` runs after the temporary file is written and fsync'ed and
// before the rename. A hook that throws simulates a crash at that point: the exception
// propagates (the temporary file is removed) and `path` keeps its old content. Pass an empty
// function to remove the hook. Not thread-safe with concurrent writes.
void setAtomicWriteFaultHookForTesting(std::function<void(const std::string& tempPath)> hook);

}  // namespace articula
