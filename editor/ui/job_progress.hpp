#pragma once
// The window of a background job (an export, a fit): centred near the top over the tiles, what
// the job works on, its progress bar and Cancel. The ui-map records it as "progress" with the
// fraction (and the step, when the job names one).
#include <string>

namespace articula::editor::ui {

// `step`: the bar's overlay ("fitting the surface"); "" shows the percentage. Returns whether
// Cancel was clicked this frame.
bool jobProgressWindow(const char* title, float scale, const std::string& what, double fraction,
                       const std::string& step = "");

}  // namespace articula::editor::ui
