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
    std::string why;
    const bool fittable = characterFittable(&why);
    if (!character_->fitted()) {
        ImGui::TextWrapped(
            "Not fitted yet. Fit fits the library's head to the mesh with the parts and "
            "landmarks as the Parts and Landmarks steps have them, and writes the character "
            "file next to the mesh.");
        if (!character_->detectError().empty()) {
            const std::string text = "The landmarks were not found: " + character_->detectError();
            ImGui::TextWrapped("%s", text.c_str());
            ui::record("detect error", "text", text);
        }
        ImGui::BeginDisabled(!fittable);
        if (ui::button("Fit")) startCharacterFit();
        ImGui::EndDisabled();
        ui::tooltip(fittable ? "Fit the head to the mesh (a worker thread; one undo step)"
                             : why.c_str());
        return;
    }
    const character::FitFigures& f = character_->file().figures;
    ImGui::TextWrapped(
        "Distance of the face's vertices to the fitted surface, in %% of the head "
        "height: mean %.2f, p95 %.2f, max %.2f. The viewport shows them (blue "
        "close, red far, grey not measured).",
        f.meanPercent, f.p95Percent, f.maxPercent);
    if (ui::button("Frame the worst region")) frameWorstFitRegion();
    ui::tooltip("Point the camera at the part of the face the surface fits worst");
    ImGui::BeginDisabled(!fittable);
    if (ui::button("Refit")) startCharacterFit();
    ImGui::EndDisabled();
    ui::tooltip(fittable ? "Fit the head again with the roles and landmarks set here, and save "
                           "the character file with the library as it is now (one undo step)"
                         : why.c_str());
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
