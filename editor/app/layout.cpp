// The editor's window layout: the tiled panels, the library and inspector windows, the status
// bar and the menu bar (drawn from the action table: actions/editor_actions.cpp).
#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName: the tiles' sizes after a user resize

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "articula/io/terminal_text.hpp"
#include "articula/library/pose_coverage.hpp"
#include "present/frame_stats.hpp"
#include "session/editor.hpp"
#include "ui/fitted_text.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

// ---- Layout ----------------------------------------------------------------------------------

// The panels tile the window (menu bar, Library | Viewport | Inspector, Timeline, status bar)
// and do not move; the user resizes them by their inner edges (the sizes are kept in the
// ImGui layout of the settings). Tiles never overlap, so their backgrounds are not drawn:
// renderScene() clears the framebuffer to the window colour, which costs llvmpipe far less
// than blending a textured quad over the whole window.
void Editor::layoutWindows() {
    const ImGuiIO& io = ImGui::GetIO();
    const float W = io.DisplaySize.x, H = io.DisplaySize.y, s = float(scale_);
    const float menuH = ImGui::GetFrameHeight(), statusH = ImGui::GetFrameHeight();
    if (layout_.reset || layout_.leftW <= 0.0f) {
        layout_.leftW = std::round(290.0f * s);
        layout_.rightW = std::round(340.0f * s);
        layout_.timelineH = std::round(235.0f * s);
    }
    // The first frame takes the sizes the saved layout has (FirstUseEver), later frames ours.
    const ImGuiCond sizeCond =
        layout_.first && !layout_.reset ? ImGuiCond_FirstUseEver : ImGuiCond_Always;
    layout_.first = layout_.reset = false;
    const float minW = 120.0f * s;
    // The Library is never narrower than its tab bar (up to its widest): ImGui would shorten
    // the labels to "Pa…", "La…" (issue 20: seven tabs with a character open).
    const float leftMin = std::clamp(libraryTabsWidth(), minW, std::max(minW, W * 0.45f));
    layout_.leftW = std::clamp(layout_.leftW, leftMin, std::max(leftMin, W * 0.45f));
    layout_.rightW = std::clamp(layout_.rightW, minW, std::max(minW, W * 0.45f));
    layout_.timelineH = std::clamp(layout_.timelineH, 80.0f * s, std::max(80.0f * s, H * 0.6f));
    const float midH = std::max(50.0f, H - menuH - statusH - layout_.timelineH);
    auto sizeOf = [](const char* name, ImVec2 fallback) {
        const ImGuiWindow* w = ImGui::FindWindowByName(name);
        return w ? w->Size : fallback;
    };

    ImGui::SetNextWindowPos({0, menuH + midH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({W, layout_.timelineH}, sizeCond);
    drawTimelineWindow();
    layout_.timelineH = sizeOf("Timeline", {W, layout_.timelineH}).y;

    ImGui::SetNextWindowPos({0, menuH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({layout_.leftW, midH}, sizeCond);
    drawLibraryWindow();
    layout_.leftW = sizeOf("Library", {layout_.leftW, midH}).x;

    ImGui::SetNextWindowPos({W - layout_.rightW, menuH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({layout_.rightW, midH}, sizeCond);
    drawInspectorWindow();
    layout_.rightW = sizeOf("Inspector", {layout_.rightW, midH}).x;

    ImGui::SetNextWindowPos({layout_.leftW, menuH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({std::max(50.0f, W - layout_.leftW - layout_.rightW), midH},
                             ImGuiCond_Always);
    drawViewport();

    ImGui::SetNextWindowPos({0, H - statusH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({W, statusH}, ImGuiCond_Always);
    drawStatusBar();
}

namespace {
// The Library's tabs: the library's, then the character's (when one is open).
constexpr const char* kLibraryTabs[] = {"Poses", "Muscles", "Net", "Info"};
constexpr const char* kCharacterTabs[] = {"Parts", "Landmarks", "Fit"};
// The tabs' padding beside their labels: half the frames' (the seven tabs then fit a Library
// that leaves the viewport room for the viseme strip's two rows at 1280 pixels).
float tabPaddingX() {
    return std::max(1.0f, std::round(0.5f * ImGui::GetStyle().FramePadding.x));
}
}  // namespace

// The Library window's width that shows every tab's label whole: ImGui's tab (frame padding
// on both sides of the text) and the spacing between tabs, and the window's padding.
float Editor::libraryTabsWidth() const {
    const ImGuiStyle& style = ImGui::GetStyle();
    float w = 2.0f * style.WindowPadding.x;
    auto add = [&](const char* label) {
        w += ImGui::CalcTextSize(label).x + 2.0f * tabPaddingX() + style.ItemInnerSpacing.x;
    };
    for (const char* label : kLibraryTabs) add(label);
    if (character_)
        for (const char* label : kCharacterTabs) add(label);
    return std::ceil(w + 2.0f);  // the tab bar's own rounding
}

void Editor::drawLibraryWindow() {
    if (ui::begin("Library", nullptr, kPanelFlags)) {
        // The bar keeps the padding it was begun with for its labels' clipping; each tab
        // measures itself with the one at its BeginTabItem.
        const ImVec2 tabPadding{tabPaddingX(), ImGui::GetStyle().FramePadding.y};
        ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, tabPadding);
        const bool bar = ImGui::BeginTabBar("panels");
        ImGui::PopStyleVar();
        if (bar) {
            auto tab = [&](const char* label, Panel p, void (Editor::*draw)()) {
                ImGuiTabItemFlags flags = 0;
                if (panelRequest_ == p) flags |= ImGuiTabItemFlags_SetSelected;
                ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, tabPadding);
                const bool open = ImGui::BeginTabItem(label, nullptr, flags);
                ImGui::PopStyleVar();  // the tab's contents keep the frames' padding
                ui::record(label, "tab", open);
                if (!open) return;
                {
                    ui::Scope scope(label);
                    if (panel_ != p) {
                        panel_ = p;
                        // Each tab's tool is armed only on it: leaving the Muscles tab
                        // disarms Place muscle, leaving Net the grid tool.
                        if (p == Panel::Net)
                            view_.tool = Tool::Grid;
                        else if (view_.tool == Tool::Grid ||
                                 (view_.tool == Tool::PlaceMuscle && p != Panel::Muscles))
                            view_.tool = Tool::Orbit;
                    }
                    (this->*draw)();
                }
                ImGui::EndTabItem();
            };
            tab(kLibraryTabs[0], Panel::Poses, &Editor::drawPosesList);
            tab(kLibraryTabs[1], Panel::Muscles, &Editor::drawMusclesList);
            tab(kLibraryTabs[2], Panel::Net, &Editor::drawNetList);
            tab(kLibraryTabs[3], Panel::Info, &Editor::drawLibraryInfo);
            if (character_) tab(kCharacterTabs[0], Panel::Parts, &Editor::drawCharacterParts);
            if (character_)
                tab(kCharacterTabs[1], Panel::Landmarks, &Editor::drawCharacterLandmarks);
            if (character_) tab(kCharacterTabs[2], Panel::Fit, &Editor::drawCharacterFit);
            panelRequest_.reset();
            ImGui::EndTabBar();
        }
    }
    ui::end();
}

void Editor::drawInspectorWindow() {
    if (ui::begin("Inspector", nullptr, kPanelFlags)) {
        switch (panel_) {
            case Panel::Poses:
                drawPoseInspector();
                break;
            case Panel::Muscles:
                drawMuscleInspector();
                break;
            case Panel::Net:
                drawNetInspector();
                break;
            case Panel::Info:
            case Panel::Parts:
            case Panel::Landmarks:
            case Panel::Fit:
                drawPoseInspector();
                break;
        }
    }
    ui::end();
}

void Editor::drawStatusBar() {
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
        ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8.0f * float(scale_), 2.0f});
    if (ui::begin("Status", nullptr, flags)) {
        const bool fresh = now_ - status_.time < 10.0;
        const std::string shown = statusShown();
        const FrameTimeSummary ft = summarizeFrameTimes(frameTimes_);
        char right[160];
        std::snprintf(right, sizeof right, "frame %.1f ms (p95 %.1f) · %.0f fps · %s%s", ft.p50,
                      ft.p95, ft.mean > 0 ? 1000.0 / ft.mean : 0.0, tessellationInfo().c_str(),
                      view_.coarse ? " · coarse while dragging" : "");
        const float s = float(scale_), w = ImGui::CalcTextSize(right).x;
        const float rightX =
            std::max(ImGui::GetWindowWidth() - w - 10.0f * s, ImGui::GetCursorPosX() + 40.0f * s);
        // The message ends short of the frame time: cut with "…" (all of it in a tooltip).
        const float room = rightX - ImGui::GetCursorPosX() - 20.0f * s;
        const std::string left = !shown.empty() && fresh
                                     ? shown
                                     : std::string(doc_.isDirty() ? "unsaved changes · " : "") +
                                           (doc_.isUntitled() ? "untitled library" : doc_.path());
        const std::string fitted = ui::fittedText(left, room);
        if (!shown.empty() && fresh)
            ImGui::TextUnformatted(fitted.c_str());
        else
            ImGui::TextDisabled("%s", fitted.c_str());
        if (fitted != left && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", left.c_str());
        ui::record("status", "text", shown);
        ImGui::SameLine(rightX);
        ImGui::TextUnformatted(right);
        ui::record("frame time", "text", ft.p50);
    }
    ui::end();
    ImGui::PopStyleVar();
}

// ---- Menus (drawn from the action table: actions/) ---------------------------------

void Editor::drawMenuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    drawMenus();
    ImGui::EndMainMenuBar();
}

}  // namespace articula::editor
