#pragma once
// Per-user directories (XDG base directories with an articula-specific override), shared by
// recovery.cpp and the editor's settings.
#include <string>

namespace articula::detail {

// $<overrideVar> when set and non-empty; else $<xdgVar>/articula when that is an absolute
// path; else $HOME/<homeRelative>/articula. Throws std::runtime_error when HOME is needed and
// unset: "cannot find the <what> directory: set <overrideVar>, <xdgVar> or HOME".
std::string userDirectory(const char* overrideVar, const char* xdgVar, const char* homeRelative,
                          const char* what);

// Creates `dir` and its parents with mode 0700 for the new ones. Throws std::runtime_error
// "cannot create <dir>: <reason>".
void ensurePrivateDirectory(const std::string& dir);

// The absolute, lexically normalised form of a path ("" stays "").
std::string absolutePath(const std::string& path);

}  // namespace articula::detail
