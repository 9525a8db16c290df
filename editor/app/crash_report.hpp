// What the editor prints when it crashes (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT): the
// signal, a raw backtrace (function names where the binary exports them, else addresses to
// feed addr2line) and where the last autosave of unsaved work is, on stderr. Then the signal's
// default action runs, so the exit status and any core dump stay what they would have been.
#pragma once

#include <string>

namespace articula::editor {

// Installs the handlers; recoveryDir is only quoted in the message ("" = there is none, so
// nothing was autosaved). Safe to call more than once; the last recoveryDir wins.
void installCrashReport(const std::string& recoveryDir);

}  // namespace articula::editor
