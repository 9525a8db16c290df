// Where the shipped pose libraries live (library_io.hpp).
#include <cstdlib>
#include <string>

#include "articula/library/library_io.hpp"

#ifndef ARTICULA_SOURCE_POSES
#error "ARTICULA_SOURCE_POSES must be defined by the build (engine/CMakeLists.txt)"
#endif

namespace articula {

std::string shippedPosesDir() {
    if (const char* dir = std::getenv("ARTICULA_DATA_DIR"); dir != nullptr && *dir != '\0')
        return std::string(dir) + "/poses";
    return ARTICULA_SOURCE_POSES;
}

std::string defaultLibraryPath() {
    return shippedPosesDir() + "/ru.json";
}

}  // namespace articula
