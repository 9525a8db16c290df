#include "articula/io/pending_temp_files.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>

namespace articula {
namespace {

// A slot is free (0), being filled (1) or holds a path the handler may unlink (2). The path
// is copied into static storage so the handler needs neither malloc nor locks.
constexpr int kSlots = 64;
struct Slot {
    std::atomic<int> state{0};
    char path[PATH_MAX];
};
Slot slots[kSlots];

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

extern "C" void removeAndReraise(int sig) {
    const int savedErrno = errno;
    for (Slot& s : slots)
        if (s.state.load() == 2) ::unlink(s.path);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(sig, &dfl, nullptr);
    errno = savedErrno;
    ::raise(sig);  // delivered when the handler returns (the signal is blocked until then)
}

}  // namespace

void removePendingTempFilesOnSignals() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;
        struct sigaction sa {};
        sa.sa_handler = removeAndReraise;
        sigemptyset(&sa.sa_mask);
        for (int other : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, other);
        sa.sa_flags = SA_RESETHAND;
        ::sigaction(sig, &sa, nullptr);
    }
}

PendingTempFile::PendingTempFile(const std::string& path) {
    if (path.size() >= PATH_MAX) return;
    for (int i = 0; i < kSlots; ++i) {
        int expected = 0;
        if (!slots[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
        slots[i].state.store(2);
        slot_ = i;
        return;
    }
}

PendingTempFile::~PendingTempFile() {
    if (slot_ >= 0) slots[slot_].state.store(0);
}

}  // namespace articula
