#pragma once
// Path helpers shared by the two atomic writers (atomic_file.cpp, atomic_output_stream.cpp).
// Internal to the engine.
#include <sys/stat.h>

#include <climits>
#include <cstdlib>
#include <string>

namespace articula::detail {

// The file a path names, following symbolic links so that saving through a link replaces
// the link's target instead of the link.
inline std::string resolveTarget(const std::string& path) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
    char buf[PATH_MAX];
    if (::realpath(path.c_str(), buf) == nullptr) return path;  // dangling: replace the link
    return buf;
}

inline std::string directoryOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

inline std::string baseOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace articula::detail
