#pragma once
// A std::ostream that replaces a file atomically once it is complete, for outputs too large
// to hold in memory (a parameter track of a long text). The bytes go to a temporary file in
// the target's directory; commit() flushes, fsyncs, renames it over the target and fsyncs
// the directory, as writeFileAtomically (atomic_file.hpp) does for a string. Until commit()
// succeeds the target is untouched: destroying the stream without committing (an error, an
// exception) removes the temporary file, and so does SIGINT or SIGTERM once
// removePendingTempFilesOnSignals (pending_temp_files.hpp) is installed. A target that is not
// a regular file (/dev/null, a FIFO, /dev/stdout) is written directly, as by the shell's `>`,
// and commit() only flushes it. Permissions, owner, links: see writeFileAtomically.
#include <memory>
#include <ostream>
#include <string>

namespace articula {

class PendingTempFile;

class AtomicOutputStream : public std::ostream {
  public:
    // Throws std::runtime_error "cannot write <path>: creating a temporary file in <dir>:
    // <strerror>", or "cannot write <path>: Permission denied" (the shell's `>` would fail).
    explicit AtomicOutputStream(const std::string& path);
    ~AtomicOutputStream() override;
    AtomicOutputStream(const AtomicOutputStream&) = delete;
    AtomicOutputStream& operator=(const AtomicOutputStream&) = delete;

    // Throws std::runtime_error "cannot write <path>: <step>: <strerror>" (the first write
    // error, or fsync / close / rename failing); the temporary file is then removed.
    void commit();

    // The first write error so far, "cannot write <path>: write: <strerror>", or "".
    std::string error() const;

  private:
    class Buffer;
    std::unique_ptr<Buffer> buffer_;
    std::string path_;
    std::string target_;
    std::string temp_;  // empty when writing directly
    std::unique_ptr<PendingTempFile> pending_;
    bool committed_ = false;
};

}  // namespace articula
