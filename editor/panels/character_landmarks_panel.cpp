// The Landmarks step of a character (issue 20): what the fit is anchored to, as the viewport
// shows them (drag one there to move it); Re-detect puts back what findLandmarks finds, as one
// undo step.
#include <imgui.h>

#include <string>

#include "articula/character/landmarks.hpp"
#include "articula/editing/character_commands.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

void Editor::drawCharacterLandmarks() {
    if (!character_) return;
    ImGui::TextWrapped(
        "Drag a landmark in the viewport to move it on the skin; the lip seam is traced again "
        "between the mouth corners. %s",
        character_->fitted() ? "Refit to apply." : "Then Fit (the Fit tab).");
    if (ui::button("Re-detect")) {
        try {
            push(makeRedetectLandmarks(character_->setup(),
                                       character::findLandmarks(character_->setupMesh())));
        } catch (const std::exception& e) {
            showError("The landmarks cannot be found", e.what());
        }
    }
    ui::tooltip("Every landmark and the lip seam as they are found on the skin");
    const CharacterSetup& setup = character_->setup();
    for (const auto& [name, p] : character::namedLandmarks(setup.landmarks))
        ImGui::Text("%-16s %8.3f %8.3f %8.3f", name.c_str(), p.x, p.y, p.z);
    ImGui::TextDisabled("lip seam: %zu points a row", setup.landmarks.seamUpper.size());
}

}  // namespace articula::editor
