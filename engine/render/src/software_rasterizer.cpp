#include "articula/render/software_rasterizer.hpp"

#include <cstdlib>

namespace articula::render {

bool useSingleThreadedSoftwareRasterizer() {
    if (std::getenv("LP_NUM_THREADS")) return false;
    return setenv("LP_NUM_THREADS", "0", 1) == 0;
}

}  // namespace articula::render
