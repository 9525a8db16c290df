// The editor's action table (ui/action_table.hpp): buildActions() fills it, menu by menu
// (file_actions.cpp, view_actions.cpp, pose_actions.cpp, playback_actions.cpp); this file draws
// the menus, shortcuts, buttons and Help window from it.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "actions/action_builders.hpp"
#include "articula/editing/library_commands.hpp"
#include "audio/audio_player.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

void Editor::buildActions() {
    // In menu order: the menus appear as their first action is added.
    buildFileActions();
    buildViewActions();
    buildPoseActions();
    buildPlaybackActions();
    buildHelpActions();
}

void Editor::drawMenus() {
    ui::Scope scope("Menu");
    for (const std::string& menu : actions_.menus()) {
        if (!ui::beginMenu(menu.c_str())) continue;
        bool first = true;
        for (const Action* a : actions_.inMenu(menu)) {
            if (a->separatorBefore && !first) ImGui::Separator();
            first = false;
            const bool can = a->canRun();
            if (a->submenu) {
                if (ui::beginMenu(a->name.c_str(), can)) {
                    a->submenu();
                    ui::endMenu();
                }
                continue;
            }
            // The ID is the fixed name: a changing label ("Undo Change …") keeps its place.
            const std::string label = a->shownName() + "###" + a->name;
            const std::string keys = a->shortcuts.empty() ? "" : a->shortcuts.front().label;
            if (ui::menuItem(label.c_str(), keys.empty() ? nullptr : keys.c_str(),
                             a->checked && a->checked(), can) &&
                can)
                a->run();
            if (!can && a->why && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
                ImGui::SetTooltip("%s", a->why().c_str());
        }
        ui::endMenu();
    }
}

void Editor::handleShortcuts() {
    if (!openModal_.empty()) return;
    const ImGuiIO& io = ImGui::GetIO();
    // The focused text field has the keys (and its own undo), but for the file commands.
    const bool typing = io.WantTextInput;
    for (const Action& a : actions_.all())
        for (const Shortcut& s : a.shortcuts) {
            if (s.empty() || !ImGui::IsKeyPressed(s.key, s.repeats)) continue;
            if (actions_.forKey(s.key, io.KeyCtrl, io.KeyShift, typing) != &a) continue;
            if (a.run && a.canRun()) a.run();
            break;  // once a press, also where two of its shortcuts share the key (+ and =)
        }
}

bool Editor::actionButton(const char* id, const char* label, bool small, float width) {
    const Action& a = actions_.get(id);
    const bool can = a.canRun();
    ImGui::BeginDisabled(!can);
    const std::string text = label ? label : a.name.c_str();
    const bool pressed =
        small ? ImGui::SmallButton(text.c_str()) : ImGui::Button(text.c_str(), {width, 0.0f});
    // In the ui-map with its action and whether it can run (what greys it out).
    ui::record(text.c_str(), "button", {{"enabled", can}, {"action", a.id}});
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        const std::string why = !can && a.why ? a.why() : "";
        const std::string keys = a.shortcutText();
        if (!why.empty())
            ImGui::SetTooltip("%s", why.c_str());
        else if (!keys.empty())
            ImGui::SetTooltip("%s (%s)", a.name.c_str(), keys.c_str());
    }
    if (pressed && can && a.run) a.run();
    return pressed && can;
}

void Editor::drawHelpWindow() {
    if (!showHelp_) return;
    const float s = float(scale_);
    // Most of the window: the table lists every action of every menu, one line each where the
    // width allows (a small window wrapped the help and hid the Edit menu's rows).
    const ImVec2 view = ImGui::GetMainViewport()->Size;
    ImGui::SetNextWindowSize({std::min(1000 * s, 0.9f * view.x), std::max(520 * s, 0.85f * view.y)},
                             ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_FirstUseEver,
                            {0.5f, 0.5f});
    if (ui::begin("Help", &showHelp_)) {
        ImGui::TextDisabled(
            "Viewport: drag orbit · right/middle drag (Shift+Alt+drag) pan · "
            "wheel zoom · Esc cancels a drag");
        if (ImGui::BeginTable("actions", 3,
                              ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
            ImGui::TableSetupColumn("Action");
            ImGui::TableSetupColumn("Keys");
            ImGui::TableSetupColumn("What it does");
            ImGui::TableHeadersRow();
            for (const std::string& menu : actions_.menus())
                for (const Action* a : actions_.inMenu(menu)) {
                    ImGui::TableNextRow();
                    ImGui::TableNextColumn();
                    ImGui::Text("%s › %s", menu.c_str(), a->name.c_str());
                    ImGui::TableNextColumn();
                    ImGui::TextUnformatted(a->shortcutText().c_str());
                    ui::record(("keys of " + a->id).c_str(), "text", a->shortcutText());
                    ImGui::TableNextColumn();
                    ImGui::TextWrapped("%s", a->help.empty() ? a->name.c_str() : a->help.c_str());
                }
            ImGui::EndTable();
        }
        // Whether the phrase is heard, and why not (said once in the status line too).
        ImGui::TextDisabled("Sound: %s", audio_->description().c_str());
        ui::record("sound", "text", audio_->description());
    }
    ui::end();
}

}  // namespace articula::editor
