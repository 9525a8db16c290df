#pragma once
// Temporary files of writes in progress, removed if the process is stopped by SIGINT or
// SIGTERM (Ctrl+C during a long `say -o`): the atomic writers register their temporary file
// here until it is renamed into place or removed. What a signal cannot clean up (kill -9) is
// swept by the next write next to the same target (atomic_file.hpp).
#include <string>

namespace articula {

// Installs handlers for SIGINT, SIGTERM and SIGHUP that unlink every pending temporary file
// (async-signal-safe: a fixed table, unlink() only), then restore the default action and re-raise
// the signal, so the exit status is the usual 128 + signal. Call once, early in main(); signals
// already ignored stay ignored.
void removePendingTempFilesOnSignals();

// A registration in the table; the destructor releases it (call it after the rename or the
// unlink, so a signal in between finds nothing or a name that no longer exists). When the
// table (64 entries) is full the file is not registered: the sweep still catches it later.
class PendingTempFile {
  public:
    explicit PendingTempFile(const std::string& path);
    ~PendingTempFile();
    PendingTempFile(const PendingTempFile&) = delete;
    PendingTempFile& operator=(const PendingTempFile&) = delete;

  private:
    int slot_ = -1;
};

}  // namespace articula
