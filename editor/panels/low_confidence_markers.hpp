#pragma once
// The alignment's low-confidence spans on the timeline (issue 21): where an animator should
// look first. A translucent band over each span of the waveform band [min, max], a mark on
// its top edge, each recorded in the ui-map as "low confidence K" (kind "low confidence",
// value {start, end} in seconds) so a GUI test can find them.
#include <imgui.h>

#include <functional>

#include "articula/align/forced_alignment.hpp"

namespace articula::editor {

// `xOf` maps seconds to the canvas's x; `scale` is the UI scale (line widths).
void drawLowConfidenceMarkers(const Alignment& alignment, ImVec2 min, ImVec2 max,
                              const std::function<float(double)>& xOf, float scale);

}  // namespace articula::editor
