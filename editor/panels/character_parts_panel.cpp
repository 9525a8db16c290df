// The Parts step of a character (issue 20): the mesh's primitives with their roles; a click on
// a role changes it through makeSetPartRole on the document's undo stack (Ctrl+Z restores it).
// While the tab is open the viewport tints each part by its role (character_view.cpp).
#include <imgui.h>

#include <string>
#include <utility>

#include "articula/editing/character_commands.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {

using character::PartRole;
constexpr std::pair<PartRole, const char*> kPartRoleLabels[] = {
    {PartRole::Skin, "skin"},
    {PartRole::Eyes, "eyes"},
    {PartRole::Other, "other"},
    {PartRole::UpperTeeth, "upper teeth"},
    {PartRole::LowerTeeth, "lower teeth + tongue"}};

}  // namespace

void Editor::drawCharacterParts() {
    if (!character_) return;
    const CharacterSetup& setup = character_->setup();
    const auto& primitives = character_->scene().mesh->primitives;
    ImGui::TextWrapped(
        "Each part's role: the skin is fitted and moves, the lower teeth and tongue follow the "
        "jaw, the rest stands still. %s",
        character_->fitted() ? "Refit to apply." : "Then the Landmarks step, then Fit.");
    for (std::size_t k = 0; k < setup.roles.size() && k < primitives.size(); ++k) {
        const std::string title =
            (setup.partNames[k].empty() ? "part " + std::to_string(k) : setup.partNames[k]) + " (" +
            std::to_string(primitives[k].positions.size()) + " vertices)";
        ui::Scope scope("part " + std::to_string(k));
        const glm::vec3 c = partRoleTint(setup.roles[k]);
        ImGui::ColorButton("##tint", {c.r, c.g, c.b, 1.0f}, ImGuiColorEditFlags_NoTooltip);
        ImGui::SameLine();
        ImGui::TextUnformatted(title.c_str());
        for (const auto& [role, label] : kPartRoleLabels) {
            // Two rows: "lower teeth + tongue" alone is most of the panel's width.
            if (role == PartRole::Eyes || role == PartRole::Other) ImGui::SameLine();
            if (ui::radioButton(label, setup.roles[k] == role) && setup.roles[k] != role)
                push(makeSetPartRole(character_->setup(), int(k), role));
        }
    }
}

}  // namespace articula::editor
