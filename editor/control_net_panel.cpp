// Grid mode (the paper's control-net editing): the selection of rest control points and
// their numeric α/β/r, symmetric about the face's midline by default.
#include <algorithm>
#include <cmath>

#include "articula/editing/library_commands.hpp"
#include "editor.hpp"
#include "widgets.hpp"

namespace articula::editor {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

Spherical clampSpherical(Spherical s) {
    s.beta = std::clamp(s.beta, -kHalfPi, kHalfPi);
    s.r = std::max(s.r, 1e-6);
    return s;
}

}  // namespace

void Editor::moveSelectedPoints(const glm::dvec3& worldDelta) {
    std::vector<ControlPointEdit> edits;
    for (const auto& [index, start] : moveStart_)
        edits.push_back({index, clampSpherical(toSpherical(toCartesian(start) + worldDelta))});
    if (symmetric_) edits = withMirroredPartners(doc_.library().head, std::move(edits));
    push(makeSetControlPoints(std::move(edits)));
}

void Editor::drawNetList() {
    const PoseLibrary& lib = doc_.library();
    const int nu = lib.head.spec.nu, nv = lib.head.spec.nv;
    ImGui::TextWrapped(
        "Grid mode edits the head's rest control net (%d × %d). Click a point to select it, "
        "Shift+click to add or remove, drag on empty space to box-select, drag a selected point "
        "to move the selection.",
        nu, nv);
    ui::checkbox("Symmetric editing", &symmetric_);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Edits also move each point's mirror partner across the midline.");
    ImGui::Text("%zu selected", selectedPoints_.size());
    if (ui::button("Select none")) selectedPoints_.clear();
    ImGui::SameLine();
    if (ui::button("Grow row") && !selectedPoints_.empty()) {
        std::set<int> grown = selectedPoints_;
        for (int k : selectedPoints_) {
            const int i = k % nu, j = k / nu;
            grown.insert((i + 1) % nu + nu * j);
            grown.insert((i + nu - 1) % nu + nu * j);
        }
        selectedPoints_ = grown;
    }
    ImGui::SameLine();
    if (ui::button("Grow column") && !selectedPoints_.empty()) {
        std::set<int> grown = selectedPoints_;
        for (int k : selectedPoints_) {
            const int j = k / nu;
            if (j + 1 < nv) grown.insert(k + nu);
            if (j > 0) grown.insert(k - nu);
        }
        selectedPoints_ = grown;
    }
    if (tool_ != Tool::Grid && ui::button("Use the grid tool")) tool_ = Tool::Grid;
}

void Editor::drawNetInspector() {
    const PoseLibrary& lib = doc_.library();
    const int nu = lib.head.spec.nu;
    ui::Scope scope("control points");
    if (selectedPoints_.empty()) {
        ImGui::TextDisabled("No control point selected.");
        ImGui::TextWrapped("Select points on the face with the Grid tool.");
        return;
    }
    auto editAll = [&](auto change) {
        std::vector<ControlPointEdit> edits;
        for (int k : selectedPoints_)
            edits.push_back({k, clampSpherical(change(lib.head.rest[k]))});
        if (symmetric_) edits = withMirroredPartners(lib.head, std::move(edits));
        return makeSetControlPoints(std::move(edits));
    };
    if (selectedPoints_.size() == 1) {
        const int k = *selectedPoints_.begin();
        const Spherical p = lib.head.rest[k];
        ImGui::Text("Point i %d, j %d (index %d)", k % nu, k / nu, k);
        double alpha = p.alpha, beta = p.beta, r = p.r;
        bool changed = ui::inputDouble("α (rad)", &alpha, 0.005);
        continuousEdit("Edit control point α", changed, [&] {
            return editAll([&](Spherical s) {
                s.alpha = alpha;
                return s;
            });
        });
        changed = ui::inputDouble("β (rad)", &beta, 0.005);
        continuousEdit("Edit control point β", changed, [&] {
            return editAll([&](Spherical s) {
                s.beta = beta;
                return s;
            });
        });
        changed = ui::inputDouble("r", &r, 0.002);
        continuousEdit("Edit control point r", changed, [&] {
            return editAll([&](Spherical s) {
                s.r = r;
                return s;
            });
        });
        if (symmetric_)
            ImGui::TextDisabled("Mirror partner: index %d", mirrorControlIndex(lib.head, k));
    } else {
        ImGui::Text("%zu points selected", selectedPoints_.size());
        static double dAlpha = 0.0, dBeta = 0.0, dR = 0.0;
        ui::inputDouble("Δα (rad)", &dAlpha, 0.005);
        ui::inputDouble("Δβ (rad)", &dBeta, 0.005);
        ui::inputDouble("Δr", &dR, 0.002);
        if (ui::button("Apply offset")) {
            push(editAll([&](Spherical s) {
                s.alpha += dAlpha;
                s.beta += dBeta;
                s.r += dR;
                return s;
            }));
        }
    }
    ui::checkbox("Symmetric editing##inspector", &symmetric_);
}

}  // namespace articula::editor
