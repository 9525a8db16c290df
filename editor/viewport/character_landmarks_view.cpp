// The Landmarks step in the viewport (issue 20): the character's landmarks and its lip seam
// drawn over the mesh at rest (the step shows the rest pose), hidden where the skin is in
// front of them (a ray from the eye to each point, cached per camera and setup); a landmark grabbed
// with the mouse follows it snapped to the rest skin (pickMesh), and on release the seam is traced
// again between the corners: the moves and the new seam are one undo step (character_commands.hpp).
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

const std::vector<char>& Editor::landmarksSeen() const {
    // Per point (the named landmarks, then the seam's upper and lower rows): in front of the
    // camera and not behind the rest skin, for this camera, canvas, setup and fit.
    const character::FaceLandmarks& l = character_->setup().landmarks;
    const render::Camera& c = view_.camera;
    const auto key =
        std::make_tuple(c.target.x, c.target.y, c.target.z, c.yaw, c.pitch, c.distance, c.fovY,
                        view_.canvasMin.x, view_.canvasMin.y, view_.canvasMax.x, view_.canvasMax.y,
                        character_->setup().revision, character_->fitRevision());
    if (landmarksSeenFor_ == key) return landmarksSeen_;
    landmarksSeenFor_ = key;
    landmarksSeen_.clear();
    auto see = [&](const glm::dvec3& fit) {
        const glm::dvec3 head = character_->fitToHead(fit);
        bool front = false;
        const ImVec2 p = project(head, &front);
        landmarksSeen_.push_back(front && !character_->restSkinHides(viewRay(p).origin, head));
    };
    for (const auto& named : character::namedLandmarks(l)) see(named.second);
    for (const auto& p : l.seamUpper) see(p);
    for (const auto& p : l.seamLower) see(p);
    return landmarksSeen_;
}

void Editor::drawLandmarkOverlay(ImDrawList* dl) {
    const character::FaceLandmarks& l = character_->setup().landmarks;
    const float s = float(scale_);
    const std::vector<char>& seen = landmarksSeen();
    const std::size_t named = character::namedLandmarks(l).size();
    dl->PushClipRect(view_.canvasMin, view_.canvasMax, true);
    // A segment of the seam is drawn when both its ends are seen (not behind the skin).
    auto seam = [&](const std::vector<glm::dvec3>& row, std::size_t first, ImU32 colour) {
        for (std::size_t k = 1; k < row.size(); ++k) {
            if (!seen[first + k - 1] || !seen[first + k]) continue;
            const ImVec2 a = project(character_->fitToHead(row[k - 1]));
            const ImVec2 b = project(character_->fitToHead(row[k]));
            dl->AddLine(a, b, colour, 1.5f * s);
        }
    };
    seam(l.seamUpper, named, IM_COL32(255, 120, 90, 230));
    seam(l.seamLower, named + l.seamUpper.size(), IM_COL32(90, 200, 255, 230));
    std::size_t index = 0;
    for (const auto& [name, point] : character::namedLandmarks(l)) {
        if (!seen[index++]) continue;  // behind the head (or the camera): not drawn, not grabbed
        const ImVec2 p = project(character_->fitToHead(point));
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
    const std::vector<char>& seen = landmarksSeen();
    std::size_t index = 0;
    for (const auto& [name, point] : character::namedLandmarks(character_->setup().landmarks)) {
        if (!seen[index++]) continue;
        const ImVec2 p = project(character_->fitToHead(point));
        const float dx = p.x - mouse.x, dy = p.y - mouse.y;
        if (dx * dx + dy * dy <= best) best = dx * dx + dy * dy, grabbed = name;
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
        character::retraceSeam(character_->setupMesh(), traced);
        push(makeSetSeam(character_->setup(), traced.seamUpper, traced.seamLower));
    } catch (const std::exception& e) {
        setStatus(std::string("The lip seam was not traced again: ") + e.what());
    }
    doc_.endGroup();
}

}  // namespace articula::editor
