#include "ui/boundary_fan.hpp"

#include <cstddef>

namespace articula::editor {

BoundaryFan spreadUnderCursor(const std::vector<float>& xs, float radius, float gap,
                              std::optional<float> cursorX) {
    BoundaryFan fan{xs, -1, -1};
    if (!cursorX) return fan;
    const float step = 2.0f * radius + gap;
    for (std::size_t first = 0; first < xs.size();) {
        std::size_t last = first;
        while (last + 1 < xs.size() && xs[last + 1] - xs[last] < 2.0f * radius) ++last;
        if (last > first) {
            const float middle = 0.5f * (xs[first] + xs[last]);
            const float half = 0.5f * step * float(last - first);
            if (*cursorX >= middle - half - radius && *cursorX <= middle + half + radius) {
                for (std::size_t k = first; k <= last; ++k)
                    fan.xs[k] = middle - half + step * float(k - first);
                fan.first = int(first);
                fan.last = int(last);
                return fan;
            }
        }
        first = last + 1;
    }
    return fan;
}

}  // namespace articula::editor
