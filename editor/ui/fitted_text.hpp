#pragma once
// Text cut to a width in the current font, for one-line places (the status line) where a
// long message must not run into what stands beside it.
#include <string>
#include <string_view>

namespace articula::editor::ui {

// `text` when it fits in `width` pixels, else its longest prefix (whole UTF-8 characters)
// that fits with "…" after it; "" when not even "…" fits.
std::string fittedText(std::string_view text, float width);

}  // namespace articula::editor::ui
