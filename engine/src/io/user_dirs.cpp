#include "articula/io/user_dirs.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace articula::detail {

namespace fs = std::filesystem;

std::string userDirectory(const char* overrideVar, const char* xdgVar, const char* homeRelative,
                          const char* what) {
    if (const char* v = std::getenv(overrideVar); v && *v) return v;
    if (const char* v = std::getenv(xdgVar); v && *v && fs::path(v).is_absolute())
        return (fs::path(v) / "articula").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (fs::path(home) / homeRelative / "articula").string();
    throw std::runtime_error(std::string("cannot find the ") + what + " directory: set " +
                             overrideVar + ", " + xdgVar + " or HOME");
}

void ensurePrivateDirectory(const std::string& dir) {
    std::error_code ec;
    fs::path missing;  // the outermost directory created here
    for (fs::path p = fs::path(dir); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        missing = p;
        if (p == p.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
    if (!fs::is_directory(dir, ec))
        throw std::runtime_error("cannot create " + dir + ": a file of that name exists");
    if (!missing.empty())
        for (fs::path p = fs::path(dir);; p = p.parent_path()) {
            fs::permissions(p, fs::perms::owner_all, fs::perm_options::replace, ec);
            if (p == missing || p.empty() || p == p.parent_path()) break;
        }
}

std::string absolutePath(const std::string& path) {
    if (path.empty()) return path;
    std::error_code ec;
    fs::path abs = fs::absolute(path, ec);
    if (ec) abs = path;
    return abs.lexically_normal().string();
}

}  // namespace articula::detail
