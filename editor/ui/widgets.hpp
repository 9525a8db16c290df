#pragma once
// Thin wrappers over ImGui widgets that also record each widget in the ui-map (ui_map.hpp)
// under its ID path, with its shown label, rectangle and value. The editor uses these instead
// of calling ImGui directly for everything a user (or a test) can click or type into.
#include <imgui.h>

#include <nlohmann/json.hpp>
#include <string>

#include "ui/slider_range.hpp"

namespace articula::editor::ui {

// An ImGui ID scope that is also a segment of the ui-map's ID paths.
class Scope {
  public:
    explicit Scope(const std::string& name);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
};

// ImGui::Begin/End with the window name as the first path segment. end() must be called
// whatever begin() returned (as with ImGui::End).
bool begin(const char* name, bool* open = nullptr, ImGuiWindowFlags flags = 0);
void end();
// BeginPopupModal / EndPopup, likewise a path segment (endPopup only when it returned true).
bool beginPopupModal(const char* name, bool* open = nullptr, ImGuiWindowFlags flags = 0);
bool beginPopup(const char* name, ImGuiWindowFlags flags = 0);
void endPopup();
bool beginMenu(const char* label, bool enabled = true);
void endMenu();
bool beginTabItem(const char* label);
void endTabItem();
bool beginChild(const char* id, ImVec2 size = {0, 0}, bool border = false,
                ImGuiWindowFlags flags = 0);
void endChild();

// Records the last item (ImGui::GetItemRectMin/Max) under `label`.
// The last item's tooltip, shown while it is hovered, and in the ui-map as "<item>/tooltip".
void tooltip(const char* text);
void record(const char* label, const char* kind, nlohmann::json value = nullptr);
// Records an arbitrary rectangle (screen coordinates) under path/id.
void recordRect(const std::string& id, const std::string& label, const char* kind, ImVec2 min,
                ImVec2 max, nlohmann::json value = nullptr);
// The current ID path ("Library/Poses").
std::string path();

bool button(const char* label, ImVec2 size = {0, 0});
bool smallButton(const char* label);
bool checkbox(const char* label, bool* value);
bool radioButton(const char* label, bool active);
bool selectable(const char* label, bool selected, ImGuiSelectableFlags flags = 0,
                ImVec2 size = {0, 0});
bool menuItem(const char* label, const char* shortcut = nullptr, bool selected = false,
              bool enabled = true);
bool sliderFloat(const char* label, float* value, float min, float max, const char* format = "%.3f",
                 ImGuiSliderFlags flags = 0);
// A slider of a library value over sliderRange(parameter, value): it always contains the value
// and widens towards the hard limit. The range stays as it was while the slider is held (a
// range that moved under the mouse would move the value with it).
bool sliderParameter(const char* label, float* value, SliderParameter parameter,
                     const char* format = "%.3f");
// The same with a soft range of its own.
bool sliderWidening(const char* label, float* value, ValueRange soft, ValueRange hard,
                    const char* format = "%.3f");
bool sliderInt(const char* label, int* value, int min, int max);
bool dragFloat(const char* label, float* value, float speed, float min, float max,
               const char* format = "%.3f");
bool dragIntRange(const char* label, int* first, int* last, int min, int max);
bool inputDouble(const char* label, double* value, double step, const char* format = "%.4f",
                 ImGuiInputTextFlags flags = 0);
bool inputText(const char* label, std::string* text, ImGuiInputTextFlags flags = 0);
bool combo(const char* label, int* current, const char* const items[], int count);
bool invisibleButton(const char* id, ImVec2 size, ImGuiButtonFlags flags = 0);

}  // namespace articula::editor::ui
