// The muscles panel: add, delete, rename, duplicate, mirror; the inspector with the centre,
// sigma, masks and the peak displacement (MODEL.md §3), and placing the centre on the face.
#include <cmath>

#include "articula/editing/library_commands.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

}  // namespace

void Editor::drawMusclesList() {
    const PoseLibrary& lib = doc_.library();
    const bool valid = muscles_.selected >= 0 && muscles_.selected < int(lib.muscles.size());
    const std::string name = valid ? lib.muscles[muscles_.selected].name : std::string();

    // The buttons are the Muscle actions (actions/pose_actions.cpp): greyed out by the action's
    // check.
    actionButton("muscle.add", "Add");
    ImGui::SameLine();
    actionButton("muscle.duplicate", "Duplicate");
    ImGui::SameLine();
    actionButton("muscle.mirror", "Mirror");
    actionButton("muscle.rename", "Rename…");
    ImGui::SameLine();
    actionButton("muscle.delete", "Delete");
    ui::checkbox("Heat map", &view_.showHeat);
    ImGui::SameLine();
    bool placing = view_.tool == Tool::PlaceMuscle;
    if (ui::checkbox("Place on face", &placing))
        view_.tool = placing ? Tool::PlaceMuscle : Tool::Orbit;
    ImGui::Separator();

    ui::beginChild("muscle list", {0, 0}, false);
    for (int k = 0; k < int(lib.muscles.size()); ++k) {
        const Muscle& m = lib.muscles[k];
        if (ui::selectable(m.name.c_str(), k == muscles_.selected)) muscles_.selected = k;
        if (!m.mirrorOf.empty()) {
            ImGui::SameLine();
            ImGui::TextDisabled("↔ %s", m.mirrorOf.c_str());
        }
    }
    if (lib.muscles.empty()) ImGui::TextDisabled("No muscles yet: Add places one on the face.");
    ui::endChild();

    muscles_.renamePrompt.draw(
        [this, name](const std::string& to) { return push(makeRenameMuscle(name, to)); },
        &openModal_);
}

void Editor::drawMuscleInspector() {
    const PoseLibrary& lib = doc_.library();
    if (muscles_.selected < 0 || muscles_.selected >= int(lib.muscles.size())) {
        ImGui::TextDisabled("No muscle selected.");
        return;
    }
    const Muscle& m = lib.muscles[muscles_.selected];
    const std::string name = m.name;
    const int nu = lib.head.spec.nu, nv = lib.head.spec.nv;
    ui::Scope scope("muscle");
    ImGui::Text("Muscle %s", name.c_str());
    ui::record("muscle name", "text", name);

    std::string description = m.description;
    bool changed = ui::inputText("Description", &description);
    continuousEdit("Describe " + name, changed,
                   [&] { return makeSetMuscleDescription(name, description); });

    if (!m.mirrorOf.empty()) {
        const Muscle resolved = resolveMirrors(lib)[muscles_.selected];
        ImGui::TextWrapped(
            "Mirror twin of %s: its geometry and amplitudes follow it (α0 "
            "negated). Edit %s to change it.",
            m.mirrorOf.c_str(), m.mirrorOf.c_str());
        ImGui::Text("Centre i %.3f, j %.3f · σ %.3f", resolved.centerI, resolved.centerJ,
                    resolved.sigma);
        if (ui::button("Unlink twin")) push(makeSetMirrorOf(name, ""));
    } else {
        float ci = float(m.centerI), cj = float(m.centerJ), sigma = float(m.sigma);
        changed = ui::dragFloat("Centre i", &ci, 0.02f, 0.0f, float(nu) - 0.001f, "%.3f");
        continuousEdit("Move " + name, changed,
                       [&] { return makeSetMuscleCentre(name, fromSlider(ci), m.centerJ); });
        changed = ui::dragFloat("Centre j", &cj, 0.02f, 0.0f, float(nv - 1), "%.3f");
        continuousEdit("Move " + name, changed,
                       [&] { return makeSetMuscleCentre(name, m.centerI, fromSlider(cj)); });
        changed = ui::sliderParameter("σ (grid steps)", &sigma, SliderParameter::Sigma, "%.2f");
        continuousEdit("Change σ of " + name, changed,
                       [&] { return makeSetMuscleSigma(name, fromSlider(sigma)); });

        MuscleMask mask = m.mask;
        bool rows = mask.rows.has_value(), columns = mask.columns.has_value();
        int r0 = rows ? mask.rows->first : 0, r1 = rows ? mask.rows->second : nv - 1;
        int c0 = columns ? mask.columns->first : 0, c1 = columns ? mask.columns->second : nu - 1;
        bool maskChanged = ui::checkbox("Mask rows", &rows);
        if (rows) {
            ImGui::SameLine();
            maskChanged |= ui::dragIntRange("##rows", &r0, &r1, 0, nv - 1);
        }
        maskChanged |= ui::checkbox("Mask columns", &columns);
        if (columns) {
            ImGui::SameLine();
            // Separate drags: a columns range may wrap around the seam (first > last).
            ImGui::PushItemWidth(60.0f * float(scale_));
            maskChanged |= ImGui::DragInt("##c0", &c0, 0.1f, 0, nu - 1);
            ui::record("##columns first", "drag", c0);
            ImGui::SameLine();
            maskChanged |= ImGui::DragInt("##c1", &c1, 0.1f, 0, nu - 1);
            ui::record("##columns last", "drag", c1);
            ImGui::PopItemWidth();
        }
        mask.rows = rows ? std::optional<std::pair<int, int>>({r0, r1}) : std::nullopt;
        mask.columns = columns ? std::optional<std::pair<int, int>>({c0, c1}) : std::nullopt;
        continuousEdit("Mask " + name, maskChanged, [&] { return makeSetMuscleMask(name, mask); });
        if (ui::button("Place on face…")) view_.tool = Tool::PlaceMuscle;
        ImGui::SameLine();
        ImGui::TextDisabled("or drag its marker");
    }

    ImGui::Separator();
    ImGui::Text("Peak displacement per unit amplitude: 1/(2π) = %.4f", 1.0 / kTwoPi);
    const std::string& owner = m.mirrorOf.empty() ? m.name : m.mirrorOf;
    const double sign = m.mirrorOf.empty() ? 1.0 : -1.0;
    if (ImGui::BeginTable("peaks", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchSame)) {
        ImGui::TableSetupColumn("pose");
        ImGui::TableSetupColumn("α peak");
        ImGui::TableSetupColumn("β peak");
        ImGui::TableSetupColumn("r peak");
        ImGui::TableHeadersRow();
        for (const Pose& p : lib.poses) {
            const auto it = p.muscles.find(owner);
            if (it == p.muscles.end()) continue;
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::PushID(p.key.c_str());
            if (ImGui::Selectable(p.key.c_str(), p.key == poses_.selected)) selectPose(p.key);
            ImGui::PopID();
            ImGui::TableNextColumn();
            ImGui::Text("%.4f", sign * peakDisplacement(it->second.alpha0));
            ImGui::TableNextColumn();
            ImGui::Text("%.4f", peakDisplacement(it->second.beta0));
            ImGui::TableNextColumn();
            ImGui::Text("%.5f", peakDisplacement(it->second.r0));
        }
        ImGui::EndTable();
    }
}

}  // namespace articula::editor
