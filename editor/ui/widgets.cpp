#include <imgui.h>
// imgui_stdlib.h needs imgui.h first.
#include <imgui_stdlib.h>
// GetActiveID: the held slider keeps its range.
#include <imgui_internal.h>

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "ui/ui_map.hpp"
#include "ui/widgets.hpp"

namespace articula::editor::ui {
namespace {

std::vector<std::string>& stack() {
    static std::vector<std::string> s;
    return s;
}

// ImGui's ID of a label is the whole label, or what follows "###"; the shown text is what
// precedes "##".
std::string idPart(const char* label) {
    const std::string s = label;
    const auto triple = s.find("###");
    return triple == std::string::npos ? s : s.substr(triple + 3);
}

std::string shownPart(const char* label) {
    const std::string s = label;
    const auto hash = s.find("##");
    return hash == std::string::npos ? s : s.substr(0, hash);
}

// Popups are windows of their own: their paths start at the popup's name.
std::vector<std::vector<std::string>>& saved() {
    static std::vector<std::vector<std::string>> s;
    return s;
}

void enterPopup(const char* name) {
    saved().push_back(std::move(stack()));
    stack() = {idPart(name)};
}

void leavePopup() {
    stack() = std::move(saved().back());
    saved().pop_back();
}

// The characters of `text` the current font has no glyph for (drawn as its fallback).
std::string missingGlyphs(const std::string& text) {
    std::string missing;
    const ImFont* font = ImGui::GetFont();
    const char* p = text.c_str();
    const char* end = p + text.size();
    while (p < end) {
        unsigned int c = 0;
        const int n = ImTextCharFromUtf8(&c, p, end);
        if (n <= 0) break;
        if (c >= 0x20 && !font->FindGlyphNoFallback(ImWchar(c))) missing.append(p, std::size_t(n));
        p += n;
    }
    return missing;
}

std::string windowName() {
    return stack().empty() ? std::string() : stack().front();
}

}  // namespace

Scope::Scope(const std::string& name) {
    ImGui::PushID(name.c_str());
    stack().push_back(name);
}

Scope::~Scope() {
    ImGui::PopID();
    stack().pop_back();
}

std::string path() {
    std::string p;
    for (const auto& s : stack()) {
        if (!p.empty()) p += '/';
        p += s;
    }
    return p;
}

void recordRect(const std::string& id, const std::string& label, const char* kind, ImVec2 min,
                ImVec2 max, nlohmann::json value) {
    UiMap* map = currentUiMap();
    if (!map || !map->enabled()) return;
    const std::string p = path();
    map->add(p.empty() ? id : p + "/" + id, label, kind, windowName(), min.x, min.y, max.x - min.x,
             max.y - min.y, ImGui::IsRectVisible(min, max), std::move(value), false,
             missingGlyphs(label));
}

void record(const char* label, const char* kind, nlohmann::json value) {
    UiMap* map = currentUiMap();
    if (!map || !map->enabled()) return;
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    const std::string p = path(), id = idPart(label);
    map->add(p.empty() ? id : p + "/" + id, shownPart(label), kind, windowName(), min.x, min.y,
             max.x - min.x, max.y - min.y, ImGui::IsItemVisible(), std::move(value),
             ImGui::IsItemActive(), missingGlyphs(shownPart(label)));
}

void tooltip(const char* text) {
    if (!ImGui::IsItemHovered()) return;
    ImGui::SetTooltip("%s", text);
    UiMap* map = currentUiMap();
    if (!map || !map->enabled()) return;
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    const std::string p = path();
    map->add((p.empty() ? "" : p + "/") + "tooltip", text, "tooltip", windowName(), min.x, min.y,
             max.x - min.x, max.y - min.y, true, text);
}

bool begin(const char* name, bool* open, ImGuiWindowFlags flags) {
    const bool shown = ImGui::Begin(name, open, flags);
    stack().push_back(idPart(name));
    return shown;
}

void end() {
    stack().pop_back();
    ImGui::End();
}

bool beginPopupModal(const char* name, bool* open, ImGuiWindowFlags flags) {
    if (!ImGui::BeginPopupModal(name, open, flags)) return false;
    enterPopup(name);
    return true;
}

bool beginPopup(const char* name, ImGuiWindowFlags flags) {
    if (!ImGui::BeginPopup(name, flags)) return false;
    enterPopup(name);
    return true;
}

void endPopup() {
    leavePopup();
    ImGui::EndPopup();
}

bool beginMenu(const char* label, bool enabled) {
    const bool open = ImGui::BeginMenu(label, enabled);
    record(label, "menu", open);
    if (open) stack().push_back(idPart(label));
    return open;
}

void endMenu() {
    stack().pop_back();
    ImGui::EndMenu();
}

bool beginTabItem(const char* label) {
    const bool open = ImGui::BeginTabItem(label);
    record(label, "tab", open);
    if (open) stack().push_back(idPart(label));
    return open;
}

void endTabItem() {
    stack().pop_back();
    ImGui::EndTabItem();
}

bool beginChild(const char* id, ImVec2 size, bool border, ImGuiWindowFlags flags) {
    const bool shown = ImGui::BeginChild(id, size, border, flags);
    stack().push_back(id);
    return shown;
}

void endChild() {
    stack().pop_back();
    ImGui::EndChild();
}

bool button(const char* label, ImVec2 size) {
    const bool pressed = ImGui::Button(label, size);
    record(label, "button");
    return pressed;
}

bool smallButton(const char* label) {
    const bool pressed = ImGui::SmallButton(label);
    record(label, "button");
    return pressed;
}

bool checkbox(const char* label, bool* value) {
    const bool changed = ImGui::Checkbox(label, value);
    record(label, "checkbox", *value);
    return changed;
}

bool radioButton(const char* label, bool active) {
    const bool pressed = ImGui::RadioButton(label, active);
    record(label, "radio", active);
    return pressed;
}

bool selectable(const char* label, bool selected, ImGuiSelectableFlags flags, ImVec2 size) {
    const bool pressed = ImGui::Selectable(label, selected, flags, size);
    record(label, "selectable", selected);
    return pressed;
}

bool menuItem(const char* label, const char* shortcut, bool selected, bool enabled) {
    const bool pressed = ImGui::MenuItem(label, shortcut, selected, enabled);
    record(label, "menu item", selected);
    return pressed;
}

bool sliderFloat(const char* label, float* value, float min, float max, const char* format,
                 ImGuiSliderFlags flags) {
    const bool changed = ImGui::SliderFloat(label, value, min, max, format, flags);
    record(label, "slider", {{"value", *value}, {"min", min}, {"max", max}});
    return changed;
}

bool sliderParameter(const char* label, float* value, SliderParameter parameter,
                     const char* format) {
    return sliderWidening(label, value, softRange(parameter), hardLimit(parameter), format);
}

bool sliderWidening(const char* label, float* value, ValueRange soft, ValueRange hard,
                    const char* format) {
    // The one slider held (only one can be), the range it had when grabbed, and how far the
    // pointer's place on it was from the value: a click grabs the value where it is (no jump
    // to the click), the range shifted by that much, so the pointer's place maps to the value
    // and a drag moves it by as much as the pointer moves. Ctrl+click types a value as before.
    static ImGuiID heldId = 0;
    static ValueRange held;
    static double offset = 0.0;
    // After a drag each slider keeps its range while its value is the one the drag left, so
    // the handle stays where it was let go; a value changed elsewhere (undo, another pose)
    // gets the range sliderRange gives it.
    struct Kept {
        ValueRange range;
        float value = 0.0f;
    };
    static std::unordered_map<ImGuiID, Kept> kept;
    const ImGuiID id = ImGui::GetID(label);
    const bool holding = ImGui::GetActiveID() == id && heldId == id;
    ValueRange range = sliderRange(double(*value), soft, hard);
    if (holding) {
        range = held;
    } else if (const auto k = kept.find(id); k != kept.end() && k->second.value == *value) {
        // Widened where the value reached the kept range's end (dragging on reaches further).
        range = {std::min(range.min, k->second.range.min),
                 std::max(range.max, k->second.range.max)};
    }
    const float before = *value;
    const bool typing = ImGui::TempInputIsActive(id);  // Ctrl+click: a value typed in
    if (holding && !typing) range = {range.min + offset, range.max + offset};
    bool changed = ImGui::SliderFloat(label, value, float(range.min), float(range.max), format);
    record(label, "slider", {{"value", *value}, {"min", range.min}, {"max", range.max}});
    if (ImGui::IsItemActivated() && ImGui::TempInputIsActive(id)) {
        offset = 0.0;  // typed, not dragged
    } else if (ImGui::IsItemActivated()) {
        // The click: the value stays, the drag moves it from there.
        offset = double(before) - double(*value);
        *value = before;
        changed = false;
    } else if (holding && !typing && changed) {
        *value = std::clamp(*value, float(hard.min), float(hard.max));
        changed = *value != before;
    }
    if (ImGui::IsItemActive()) {
        if (heldId != id) held = range;
        heldId = id;
    } else if (heldId == id) {
        heldId = 0;
        // Let go: the range it was dragged on stays (the handle stays where it was let go).
        kept[id] = {typing ? range : ValueRange{held.min + offset, held.max + offset}, *value};
    }
    return changed;
}

bool sliderInt(const char* label, int* value, int min, int max) {
    const bool changed = ImGui::SliderInt(label, value, min, max);
    record(label, "slider", {{"value", *value}, {"min", min}, {"max", max}});
    return changed;
}

bool dragFloat(const char* label, float* value, float speed, float min, float max,
               const char* format) {
    const bool changed = ImGui::DragFloat(label, value, speed, min, max, format);
    record(label, "drag", {{"value", *value}, {"min", min}, {"max", max}});
    return changed;
}

bool dragIntRange(const char* label, int* first, int* last, int min, int max) {
    const bool changed = ImGui::DragIntRange2(label, first, last, 0.1f, min, max);
    record(label, "range", {*first, *last});
    return changed;
}

bool inputDouble(const char* label, double* value, double step, const char* format,
                 ImGuiInputTextFlags flags) {
    const bool changed = ImGui::InputDouble(label, value, step, step * 10, format, flags);
    record(label, "number", *value);
    return changed;
}

bool inputText(const char* label, std::string* text, ImGuiInputTextFlags flags) {
    const bool changed = ImGui::InputText(label, text, flags);
    record(label, "text", *text);
    return changed;
}

bool combo(const char* label, int* current, const char* const items[], int count) {
    const char* preview = *current >= 0 && *current < count ? items[*current] : "";
    const bool open = ImGui::BeginCombo(label, preview);
    record(label, "combo", preview);
    bool changed = false;
    if (open) {
        // The items are widgets too: "<path>/<combo id>/<item>".
        stack().push_back(idPart(label));
        for (int k = 0; k < count; ++k) {
            ImGui::PushID(k);
            if (selectable(items[k], k == *current) && k != *current) {
                *current = k;
                changed = true;
            }
            ImGui::PopID();
        }
        stack().pop_back();
        ImGui::EndCombo();
    }
    return changed;
}

bool invisibleButton(const char* id, ImVec2 size, ImGuiButtonFlags flags) {
    const bool pressed = ImGui::InvisibleButton(id, size, flags);
    record(id, "area");
    return pressed;
}

}  // namespace articula::editor::ui
