// The Landmarks step in the viewport (issue 20): the character's landmarks and its lip seam
// drawn over the mesh; a landmark grabbed with the mouse follows it snapped to the rest skin
// (pickMesh), and on release the seam is traced again between the corners: the moves and the
// new seam are one undo step (character_commands.hpp).
#include <imgui.h>

#include <cmath>
#include <string>

#include "articula/character/landmarks.hpp"
#include "articula/editing/character_commands.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {

constexpr float kLandmarkRadius = 5.0f;  // pixels (times the UI scale)
constexpr float kGrabRadius = 12.0f;     // pixels (times the UI scale)

}  // namespace

void Editor::drawLandmarkOverlay(ImDrawList* dl) {
    const character::FaceLandmarks& l = character_->setup().landmarks;
    const float s = float(scale_);
    dl->PushClipRect(view_.canvasMin, view_.canvasMax, true);
    auto seam = [&](const std::vector<glm::dvec3>& row, ImU32 colour) {
        for (std::size_t k = 1; k < row.size(); ++k) {
            bool f0 = false, f1 = false;
            const ImVec2 a = project(character_->fitToHead(row[k - 1]), &f0);
            const ImVec2 b = project(character_->fitToHead(row[k]), &f1);
            if (f0 && f1) dl->AddLine(a, b, colour, 1.5f * s);
        }
    };
    seam(l.seamUpper, IM_COL32(255, 120, 90, 230));
    seam(l.seamLower, IM_COL32(90, 200, 255, 230));
    for (const auto& [name, point] : character::namedLandmarks(l)) {
        bool front = false;
        const ImVec2 p = project(character_->fitToHead(point), &front);
        if (!front) continue;
        const bool grabbed = view_.gesture.kind == ViewportGesture::Kind::MoveLandmark &&
                             view_.gesture.landmark == name;
        const float r = kLandmarkRadius * s;
        dl->AddCircleFilled(p, r,
                            grabbed ? IM_COL32(255, 230, 80, 255) : IM_COL32(120, 255, 140, 230));
        dl->AddCircle(p, r, IM_COL32(20, 20, 20, 230), 0, 1.0f * s);
        if (ImGui::IsMouseHoveringRect({p.x - r, p.y - r}, {p.x + r, p.y + r}))
            ImGui::SetTooltip("%s (drag to move it on the skin)", name.c_str());
        ui::recordRect("landmark " + name, name, "point", {p.x - r, p.y - r}, {p.x + r, p.y + r},
                       {point.x, point.y, point.z});
    }
    dl->PopClipRect();
}

bool Editor::beginLandmarkDrag(ImVec2 mouse) {
    const float radius = kGrabRadius * float(scale_);
    float best = radius * radius;
    std::string grabbed;
    for (const auto& [name, point] : character::namedLandmarks(character_->setup().landmarks)) {
        bool front = false;
        const ImVec2 p = project(character_->fitToHead(point), &front);
        const float dx = p.x - mouse.x, dy = p.y - mouse.y;
        if (front && dx * dx + dy * dy <= best) best = dx * dx + dy * dy, grabbed = name;
    }
    if (grabbed.empty()) return false;
    if (doc_.inGroup()) doc_.endGroup();
    doc_.beginGroup("Move landmark " + grabbed);
    view_.gesture.landmark = grabbed;
    return true;
}

void Editor::dragLandmark(ImVec2 mouse) {
    const auto hit = character_->pickRestSkin(viewRay(mouse));
    if (!hit) return;  // off the skin: the landmark stays where it was last on it
    push(makeMoveLandmark(character_->setup(), view_.gesture.landmark, *hit));
}

void Editor::endLandmarkDrag() {
    if (!doc_.inGroup()) return;
    character::FaceLandmarks traced = character_->setup().landmarks;
    try {
        character::retraceSeam(*character_->scene().mesh, traced);
        push(makeSetSeam(character_->setup(), traced.seamUpper, traced.seamLower));
    } catch (const std::exception& e) {
        setStatus(std::string("The lip seam was not traced again: ") + e.what());
    }
    doc_.endGroup();
}

}  // namespace articula::editor
