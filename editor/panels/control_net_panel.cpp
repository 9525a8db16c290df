// Grid mode (the paper's control-net editing): the selection of rest control points and
// their numeric α/β/r, symmetric about the face's midline by default.
#include <algorithm>
#include <cmath>

#include "articula/editing/library_commands.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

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
    for (const auto& [index, start] : view_.gesture.moveStart)
        edits.push_back({index, clampSpherical(toSpherical(toCartesian(start) + worldDelta))});
    if (grid_.symmetric) edits = withMirroredPartners(doc_.library().head, std::move(edits));
    push(makeSetControlPoints(std::move(edits)));
}

void Editor::growSelection(bool alongRow) {
    const SurfaceSpec& spec = doc_.library().head.spec;
    const int nu = spec.nu, nv = spec.nv;
    std::set<int> grown = grid_.selected;
    for (int k : grid_.selected) {
        const int i = k % nu, j = k / nu;
        if (alongRow) {
            grown.insert((i + 1) % nu + nu * j);  // columns wrap around the head
            grown.insert((i + nu - 1) % nu + nu * j);
        } else {
            if (j + 1 < nv) grown.insert(k + nu);
            if (j > 0) grown.insert(k - nu);
        }
    }
    grid_.selected = grown;
}

void Editor::drawNetList() {
    const PoseLibrary& lib = doc_.library();
    const int nu = lib.head.spec.nu, nv = lib.head.spec.nv;
    ImGui::TextWrapped(
        "Grid mode edits the head's rest control net (%d × %d). Click a point to select it, "
        "Shift+click to add or remove, drag on empty space to box-select, drag a selected point "
        "to move the selection.",
        nu, nv);
    ui::checkbox("Symmetric editing", &grid_.symmetric);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Edits also move each point's mirror partner across the midline.");
    ImGui::Text("%zu selected", grid_.selected.size());
    // The Grid actions (actions/pose_actions.cpp): greyed out without a selection.
    actionButton("grid.selectNone", "Select none");
    ImGui::SameLine();
    actionButton("grid.growRow", "Grow row");
    ImGui::SameLine();
    actionButton("grid.growColumn", "Grow column");
    if (view_.tool != Tool::Grid && ui::button("Use the grid tool")) view_.tool = Tool::Grid;
}

void Editor::drawNetInspector() {
    const PoseLibrary& lib = doc_.library();
    const int nu = lib.head.spec.nu;
    ui::Scope scope("control points");
    if (grid_.selected.empty()) {
        ImGui::TextDisabled("No control point selected.");
        ImGui::TextWrapped("Select points on the face with the Grid tool.");
        return;
    }
    auto editAll = [&](auto change) {
        std::vector<ControlPointEdit> edits;
        for (int k : grid_.selected) edits.push_back({k, clampSpherical(change(lib.head.rest[k]))});
        if (grid_.symmetric) edits = withMirroredPartners(lib.head, std::move(edits));
        return makeSetControlPoints(std::move(edits));
    };
    if (grid_.selected.size() == 1) {
        const int k = *grid_.selected.begin();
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
        if (grid_.symmetric)
            ImGui::TextDisabled("Mirror partner: index %d", mirrorControlIndex(lib.head, k));
    } else {
        ImGui::Text("%zu points selected", grid_.selected.size());
        double &dAlpha = grid_.dAlpha, &dBeta = grid_.dBeta, &dR = grid_.dR;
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
    ui::checkbox("Symmetric editing##inspector", &grid_.symmetric);
}

}  // namespace articula::editor
