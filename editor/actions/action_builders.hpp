#pragma once
// Small builders for the editor's action table: shortcuts written as menus show them.
#include <GLFW/glfw3.h>

#include "ui/action_table.hpp"

namespace articula::editor {

inline Shortcut key(int code, const char* label, bool repeats = false) {
    Shortcut s;
    s.key = code;
    s.label = label;
    s.repeats = repeats;
    return s;
}

inline Shortcut ctrl(int code, const char* label, bool shift = false, bool whileTyping = false) {
    Shortcut s = key(code, label);
    s.ctrl = true;
    s.shift = shift;
    s.whileTyping = whileTyping;
    return s;
}

inline Shortcut repeating(Shortcut s) {
    s.repeats = true;
    return s;
}

// A toggle's run and checked functions over one flag of the view state.
inline auto toggle(bool* flag) {
    return [flag] { *flag = !*flag; };
}
inline auto state(const bool* flag) {
    return [flag] { return *flag; };
}

}  // namespace articula::editor
