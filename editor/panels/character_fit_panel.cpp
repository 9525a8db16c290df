// The Fit step of a character (issue 20): the fit's figures, Refit from the parts and
// landmarks as the Parts and Landmarks steps left them (fitCharacterFrom on the fit job, the
// character file written again in place, atomically, with the document's library), and while
// the tab is open the viewport's heat map of each vertex's distance to the fitted surface,
// with "Frame the worst region".
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

void Editor::drawCharacterFit() {
    if (!character_) return;
    const character::FitFigures& f = character_->file().figures;
    ImGui::TextWrapped(
        "Distance of the face's vertices to the fitted surface, in %% of the head "
        "height: mean %.2f, p95 %.2f, max %.2f. The viewport shows them (blue "
        "close, red far, grey not measured).",
        f.meanPercent, f.p95Percent, f.maxPercent);
    if (ui::button("Frame the worst region")) frameWorstFitRegion();
    ui::tooltip("Point the camera at the part of the face the surface fits worst");
    ImGui::BeginDisabled(bool(fitJob_));
    if (ui::button("Refit")) startRefit();
    ImGui::EndDisabled();
    ui::tooltip(
        "Fit the head again with the roles and landmarks set here, and save the "
        "character file with the library as it is now");
}

bool Editor::startRefit() {
    if (fitJob_ || !character_) return false;
    FitJobInput input;
    input.meshPath = character_->meshPath();
    input.characterPath = character_->path();
    input.library = doc_.library();
    input.mesh = *character_->scene().mesh;
    input.mesh->path = character_->meshPath();
    const CharacterSetup& setup = character_->setup();
    for (std::size_t k = 0; k < input.mesh->primitives.size() && k < setup.roles.size(); ++k)
        input.mesh->primitives[k].role = setup.roles[k];
    input.landmarks = setup.landmarks;
    fitJob_ = std::make_unique<FitJob>(std::move(input));
    refitFrom_ = {documentSerial_, doc_.revision()};
    setStatus("Refitting " + character_->path() + "…");
    return true;
}

void Editor::frameWorstFitRegion() {
    try {
        const character::FitDistances& d = character_->fitDistances();
        const glm::dvec3 centre = character_->fitToHead(d.worstCentre);
        const double radius = glm::length(
            character_->fitToHead(d.worstCentre + glm::dvec3(d.worstRadius, 0.0, 0.0)) - centre);
        view_.camera.target = glm::vec3(centre);
        // The region fills about half the view's height.
        view_.camera.distance =
            float(std::max(2.0 * radius, 0.05) / std::tan(0.5 * double(view_.camera.fovY)));
        char where[96];
        std::snprintf(where, sizeof where,
                      "Framed the worst fit region (%.2f %% of the head height)", d.maxPercent);
        setStatus(where);
    } catch (const std::exception& e) {
        setStatus(std::string("No fit distances: ") + e.what());
    }
}

}  // namespace articula::editor
