#include "app/crash_report.hpp"

#include <execinfo.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>

namespace articula::editor {
namespace {

// The handler allocates nothing and uses no stdio (the state may be corrupt): the message is
// composed at install time into a fixed buffer, and backtrace()'s unwinder is loaded then.
char gRecoveryNote[1024] = "";

void writeAll(const char* s) {
    std::size_t n = std::strlen(s);
    while (n > 0) {
        const ssize_t w = ::write(STDERR_FILENO, s, n);
        if (w <= 0) return;
        s += w;
        n -= std::size_t(w);
    }
}

void onCrash(int sig) {
    writeAll("\narticula-editor crashed: ");
    writeAll(sigabbrev_np(sig) ? sigabbrev_np(sig) : "signal");
    writeAll(". Backtrace:\n");
    void* frames[64];
    const int n = ::backtrace(frames, 64);
    ::backtrace_symbols_fd(frames, n, STDERR_FILENO);
    writeAll(gRecoveryNote);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

}  // namespace

void installCrashReport(const std::string& recoveryDir) {
    if (recoveryDir.empty())
        std::snprintf(gRecoveryNote, sizeof gRecoveryNote,
                      "Unsaved work was not autosaved: there is no state directory (set "
                      "ARTICULA_STATE_DIR, XDG_STATE_HOME or HOME).\n");
    else
        std::snprintf(gRecoveryNote, sizeof gRecoveryNote,
                      "Unsaved work is autosaved every few seconds to %s; the next start offers "
                      "to restore it.\n",
                      recoveryDir.c_str());
    void* warmUp[1];
    ::backtrace(warmUp, 1);  // loads libgcc's unwinder now, not inside the handler
    struct sigaction action {};
    action.sa_handler = onCrash;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(sig, &action, nullptr);
}

}  // namespace articula::editor
