#include "ui/job_progress.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // BringWindowToDisplayFront

#include <cstdio>

#include "ui/widgets.hpp"

namespace articula::editor::ui {

bool jobProgressWindow(const char* title, float scale, const std::string& what, double fraction,
                       const std::string& step) {
    const ImGuiViewport* view = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos({view->Pos.x + view->Size.x * 0.5f, view->Pos.y + 160.0f * scale},
                            ImGuiCond_Always, {0.5f, 0.0f});
    ImGui::SetNextWindowSize({420.0f * scale, 0.0f});
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings;
    bool cancel = false;
    if (begin(title, nullptr, flags)) {
        ImGui::BringWindowToDisplayFront(ImGui::GetCurrentWindow());  // over the tiles
        ImGui::TextUnformatted(what.c_str());
        char percent[32];
        std::snprintf(percent, sizeof percent, "%.0f %%", 100.0 * fraction);
        ImGui::ProgressBar(float(fraction), {-1.0f, 0.0f}, step.empty() ? percent : step.c_str());
        if (step.empty())
            record("progress", "progress", {{"fraction", fraction}});
        else
            record("progress", "progress", {{"fraction", fraction}, {"step", step}});
        cancel = button("Cancel");
    }
    end();
    return cancel;
}

}  // namespace articula::editor::ui
