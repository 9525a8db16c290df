#pragma once
// What several fuzz targets share: the shipped Russian library, loaded once (a target that
// speaks fuzzed input needs a real library; ARTICULA_POSES_DIR comes from fuzz/CMakeLists.txt).
#include <cstdlib>
#include <string>

#include "articula/library/library_io.hpp"

namespace articula::fuzz {

inline const PoseLibrary& shippedLibrary() {
    static const PoseLibrary library = [] {
        LoadResult r = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
        if (!r.ok()) std::abort();
        return *r.library;
    }();
    return library;
}

}  // namespace articula::fuzz
