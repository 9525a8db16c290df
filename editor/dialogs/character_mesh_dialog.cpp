// "Where is the mesh?": a character whose mesh moved (or changed) asks for it, says what
// happened and opens once the fitted mesh is given (its sha256 checked).
#include <imgui.h>

#include "articula/io/terminal_text.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

void Editor::drawFindMeshModal() {
    constexpr const char* kTitle = "Where is the character's mesh?";
    if (findMesh_.opening && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup(kTitle);
        findMesh_.opening = false;
    }
    const float s = float(scale_);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            {0.5f, 0.5f});
    if (!ui::beginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    openModal_ = kTitle;
    if (findMesh_.problem) {
        ImGui::PushTextWrapPos(620 * s);
        ImGui::TextUnformatted(printable(findMesh_.problem->message).c_str());
        ImGui::PopTextWrapPos();
        ui::record("message", "text", findMesh_.problem->message);
    }
    ImGui::SetNextItemWidth(620 * s);
    ui::inputText("Mesh file", &findMesh_.path);
    if (!findMesh_.error.empty()) {
        ImGui::PushTextWrapPos(620 * s);
        ImGui::TextColored({1.0f, 0.45f, 0.4f, 1.0f}, "%s", printable(findMesh_.error).c_str());
        ImGui::PopTextWrapPos();
        ui::record("error", "text", findMesh_.error);
    }
    if (ui::button("Open with this mesh", {200 * s, 0}) && findMesh_.problem) {
        findMesh_.error.clear();
        if (openCharacter(findMesh_.problem->characterPath, findMesh_.path)) {
            findMesh_ = {};
            ImGui::CloseCurrentPopup();
        }
    }
    ImGui::SameLine();
    if (ui::button("Cancel", {120 * s, 0})) {
        if (findMesh_.problem)
            setStatus("Not opened: " + findMesh_.problem->characterPath + " (its mesh is missing)");
        findMesh_ = {};
        ImGui::CloseCurrentPopup();
    }
    ui::endPopup();
}

}  // namespace articula::editor
