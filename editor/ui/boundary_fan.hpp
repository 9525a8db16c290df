#pragma once
// Stacked boundaries spread under the cursor. Zero-length phonemes put several boundaries at
// one x (five at one spot after an align), and boundaries closer together than a grab zone
// hide each other: only one of them could be grabbed. A run of boundaries whose grab zones
// overlap (neighbours less than 2 * radius apart) is a cluster; while the cursor is over the
// span the cluster would take spread out, its boundaries are drawn and grabbed there instead,
// `2 * radius + gap` apart in time order, centred on the cluster's middle. The spread
// closes when the cursor leaves it. Pixels throughout; xs in time order.
#include <optional>
#include <vector>

namespace articula::editor {

struct BoundaryFan {
    std::vector<float> xs;      // where each boundary is drawn and grabbed (spread or not)
    int first = -1, last = -1;  // the spread cluster [first, last], -1 when none is
};

BoundaryFan spreadUnderCursor(const std::vector<float>& xs, float radius, float gap,
                              std::optional<float> cursorX);

}  // namespace articula::editor
