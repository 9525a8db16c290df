#include "ui/fitted_text.hpp"

#include <imgui.h>

#include <cstddef>

namespace articula::editor::ui {

std::string fittedText(std::string_view text, float width) {
    const auto widthOf = [](std::string_view s) {
        return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x;
    };
    if (widthOf(text) <= width) return std::string(text);
    static constexpr std::string_view kEllipsis = "\u2026";
    const float room = width - widthOf(kEllipsis);
    if (room < 0) return "";
    // The longest prefix that fits, found by halving over byte lengths, then moved back to
    // the start of a UTF-8 character (never after a lead byte without its continuations).
    std::size_t lo = 0, hi = text.size();
    while (lo < hi) {
        const std::size_t mid = (lo + hi + 1) / 2;
        if (widthOf(text.substr(0, mid)) <= room)
            lo = mid;
        else
            hi = mid - 1;
    }
    while (lo > 0 && lo < text.size() && (static_cast<unsigned char>(text[lo]) & 0xC0) == 0x80)
        --lo;
    return std::string(text.substr(0, lo)) + std::string(kEllipsis);
}

}  // namespace articula::editor::ui
