#include "panels/low_confidence_markers.hpp"

#include <algorithm>
#include <string>

#include "ui/widgets.hpp"

namespace articula::editor {

void drawLowConfidenceMarkers(const Alignment& alignment, ImVec2 min, ImVec2 max,
                              const std::function<float(double)>& xOf, float scale) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float mark = 3.0f * scale;
    for (std::size_t k = 0; k < alignment.lowConfidenceSpans.size(); ++k) {
        const TimeSpan& span = alignment.lowConfidenceSpans[k];
        // At least 2 px wide, so a 30 ms span on a long take still shows.
        float a = xOf(span.start), b = std::max(xOf(span.end), a + 2.0f * scale);
        dl->AddRectFilled({a, min.y}, {b, max.y}, IM_COL32(230, 110, 90, 40));
        dl->AddRectFilled({a, min.y}, {b, min.y + mark}, IM_COL32(230, 110, 90, 220));
        ui::recordRect("low confidence " + std::to_string(k), "low confidence", "low confidence",
                       {a, min.y}, {b, max.y}, {{"start", span.start}, {"end", span.end}});
    }
}

}  // namespace articula::editor
