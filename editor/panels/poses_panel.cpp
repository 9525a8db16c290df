// The poses panel: the library's keys with the alphabet's coverage, pose management (new,
// rename, delete, copy/paste, record the current face, compare), and the pose inspector with
// α0/β0/r0/σ sliders for every muscle and the live mouth read-outs.

#include <imgui.h>
// imgui_stdlib.h needs imgui.h first.
#include <imgui_stdlib.h>

#include <cmath>

#include "articula/editing/library_commands.hpp"
#include "articula/library/pose_coverage.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

}  // namespace

void Editor::drawPosesList() {
    const PoseLibrary& lib = doc_.library();
    const float s = float(scale_);
    const PoseCoverage coverage = poseCoverage(lib);
    if (coverage.total() > 0) {
        ImGui::Text("Coverage: %d / %d letters", coverage.covered, coverage.total());
        ui::record("coverage", "text", {coverage.covered, coverage.total()});
        if (coverage.covered < coverage.total()) {
            ImGui::TextDisabled("Missing (click to add):");
            ui::Scope missing("missing");
            for (const LetterCoverage& c : coverage.letters) {
                if (c.source != LetterCoverage::Source::Missing) continue;
                ImGui::SameLine();
                if (ImGui::GetCursorPosX() > ImGui::GetWindowWidth() - 30 * s) ImGui::NewLine();
                if (ui::smallButton(c.letter.c_str())) {
                    Pose p;
                    p.key = c.letter;
                    if (push(makeAddPose(p))) selectPose(c.letter);
                }
            }
        }
    } else {
        ImGui::TextDisabled("The library names no alphabet (set it in the Info tab).");
    }
    ImGui::Separator();

    // The buttons are the Pose actions (actions/pose_actions.cpp): greyed out by the action's
    // check.
    actionButton("pose.new", "New…");
    ImGui::SameLine();
    actionButton("pose.rename", "Rename…");
    ImGui::SameLine();
    actionButton("pose.delete", "Delete");
    actionButton("pose.copy", "Copy");
    ImGui::SameLine();
    actionButton("pose.paste", "Paste");
    ImGui::SameLine();
    actionButton("pose.record");

    // Compare: A/B toggle or onion skin against another pose.
    {
        ui::Scope compare("compare");
        ImGui::TextUnformatted("Compare");
        ImGui::SameLine();
        if (ui::radioButton("Off", compare_.mode == CompareMode::Off))
            compare_.mode = CompareMode::Off;
        ImGui::SameLine();
        if (ui::radioButton("A/B", compare_.mode == CompareMode::AB))
            compare_.mode = CompareMode::AB;
        ImGui::SameLine();
        if (ui::radioButton("Onion", compare_.mode == CompareMode::Onion))
            compare_.mode = CompareMode::Onion;
        if (compare_.mode != CompareMode::Off) {
            ImGui::SetNextItemWidth(-1);
            if (ImGui::BeginCombo("##with",
                                  compare_.key.empty() ? "with…" : compare_.key.c_str())) {
                for (const Pose& p : lib.poses)
                    if (ui::selectable(p.key.c_str(), p.key == compare_.key)) compare_.key = p.key;
                ImGui::EndCombo();
            }
            ui::record("with", "combo", compare_.key);
            if (compare_.mode == CompareMode::AB && !compare_.key.empty()) {
                if (ui::checkbox("Show B", &compare_.showB)) view_.source = FaceSource::Pose;
            }
        }
    }
    ImGui::Separator();

    ui::beginChild("pose list", {0, 0}, false);
    for (const Pose& p : lib.poses) {
        const bool selected = p.key == poses_.selected;
        if (ui::selectable(p.key.c_str(), selected, 0, {40 * s, 0})) selectPose(p.key);
        // A pose just recorded or added is brought into view (the middle of the list).
        if (p.key == poses_.scrollTo) {
            if (!ImGui::IsItemVisible()) ImGui::SetScrollHereY(0.5f);
            poses_.scrollTo.clear();
        }
        ImGui::SameLine();
        std::string info = p.label;
        if (p.keepsPrevious) info += info.empty() ? "keeps previous" : " · keeps previous";
        if (p.duration)
            info += (info.empty() ? "" : " · ") + std::to_string(*p.duration).substr(0, 4) + " s";
        if (!p.muscles.empty())
            info += (info.empty() ? "" : " · ") + std::to_string(p.muscles.size()) +
                    (p.muscles.size() == 1 ? " muscle" : " muscles");
        ImGui::TextDisabled("%s", info.c_str());
    }
    ui::endChild();

    // Popups of this panel.
    poses_.newPrompt.draw(
        [this](const std::string& key) {
            Pose p;
            p.key = key;
            if (!push(makeAddPose(p))) return false;
            selectPose(key);
            poses_.scrollTo = key;
            return true;
        },
        &openModal_);
    poses_.renamePrompt.draw(
        [this](const std::string& key) {
            if (!push(makeRenamePose(poses_.selected, key))) return false;
            poses_.selected = key;
            return true;
        },
        &openModal_);
}

void Editor::drawRecordPopup() {
    if (poses_.recordOpening && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Record face");
        poses_.recordOpening = false;
        poses_.recordReplacing.clear();
    }
    if (!ui::beginPopup("Record face")) return;
    openModal_ = "Record face";
    ImGui::TextUnformatted("Assign the face as it stands now to the letter:");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    bool record = ui::inputText("Letter", &poses_.recordKey, ImGuiInputTextFlags_EnterReturnsTrue);
    record |= ui::button("Record");
    const PoseLibrary& lib = doc_.library();
    // Onto a letter that has a pose: ask first (the replacement is one undo step).
    if (!poses_.recordReplacing.empty() && poses_.recordReplacing != poses_.recordKey)
        poses_.recordReplacing.clear();
    if (record && lib.findPose(poses_.recordKey) && poses_.recordReplacing != poses_.recordKey) {
        poses_.recordReplacing = poses_.recordKey;
        record = false;
    }
    if (!poses_.recordReplacing.empty()) {
        ImGui::Separator();
        ImGui::Text("%s already has a pose. Replace it with this face?",
                    poses_.recordReplacing.c_str());
        ImGui::TextDisabled("(Edit > Undo brings the old pose back.)");
        ui::record("replace question", "text", poses_.recordReplacing);
        if (ui::button("Replace")) record = true;
        ImGui::SameLine();
        if (ui::button("Cancel")) {
            poses_.recordReplacing.clear();
            ImGui::CloseCurrentPopup();
        }
    }
    if (record) {
        std::unique_ptr<Command> command;
        if (view_.source == FaceSource::Timeline && playback_.timeline) {
            ensureField();
            if (field_) command = makeRecordFaceAsPose(lib, poses_.recordKey, currentAmplitudes());
        } else if (const Pose* p = shownPose()) {
            command = makeRecordFaceAsPose(poses_.recordKey, p->muscles);
        }
        if (command && push(std::move(command))) {
            setStatus("Recorded the face as " + poses_.recordKey);
            selectPose(poses_.recordKey);
            poses_.scrollTo = poses_.recordKey;
            poses_.recordReplacing.clear();
            ImGui::CloseCurrentPopup();
        }
    }
    ui::endPopup();
}

void Editor::drawPoseInspector() {
    const PoseLibrary& lib = doc_.library();
    const Pose* pose = selectedPose();
    if (!pose) {
        ImGui::TextDisabled("No pose selected.");
        return;
    }
    const std::string key = pose->key;
    ui::Scope scope("pose");
    ImGui::Text("Pose %s", key.c_str());
    ui::record("pose key", "text", key);

    std::string label = pose->label;
    bool changed = ui::inputText("Label", &label);
    continuousEdit("Label pose " + key, changed, [&] { return makeSetPoseLabel(key, label); });

    bool ownDuration = pose->duration.has_value();
    if (ui::checkbox("Own duration", &ownDuration))
        push(makeSetPoseDuration(
            key, ownDuration ? std::optional<double>(lib.defaultDuration) : std::nullopt));
    if (pose->duration) {
        float d = float(*pose->duration);
        changed = ui::sliderParameter("Duration", &d, SliderParameter::PoseDuration, "%.3f s");
        continuousEdit("Change duration of " + key, changed,
                       [&] { return makeSetPoseDuration(key, fromSlider(d)); });
    }
    bool keeps = pose->keepsPrevious;
    if (ui::checkbox("Keeps the previous shape", &keeps))
        push(makeSetPoseKeepsPrevious(key, keeps));

    // Live read-outs of the face shown (MouthMeter on the displayed net).
    ImGui::Separator();
    if (meter_) {
        const MouthMetrics& r = meter_->rest();
        ImGui::Text("Mouth open  %.4f  (rest %.4f)", mouth_.open, r.open);
        ui::record("mouth open", "text", mouth_.open);
        ImGui::Text("Width       %.4f  (rest %.4f)", mouth_.width, r.width);
        ui::record("mouth width", "text", mouth_.width);
        ImGui::Text("Protrusion  %+.4f", mouth_.protrusion);
        ui::record("protrusion", "text", mouth_.protrusion);
    } else {
        ImGui::TextDisabled("No lip landmarks: no mouth read-outs.");
    }
    ImGui::Separator();

    if (lib.muscles.empty()) {
        ImGui::TextWrapped("The library has no muscles yet: add them in the Muscles tab.");
        return;
    }
    ImGui::TextDisabled("Peak displacement = amplitude / 2π");
    for (int k = 0; k < int(lib.muscles.size()); ++k) {
        const Muscle& m = lib.muscles[k];
        ui::Scope muscleScope(m.name);
        ImGui::PushStyleColor(ImGuiCol_Text, k == muscles_.selected
                                                 ? ImVec4(1.0f, 0.9f, 0.3f, 1.0f)
                                                 : ImGui::GetStyleColorVec4(ImGuiCol_Text));
        if (ui::selectable(m.name.c_str(), k == muscles_.selected)) muscles_.selected = k;
        ImGui::PopStyleColor();
        if (!m.mirrorOf.empty()) {
            ImGui::SameLine();
            ImGui::TextDisabled("mirrors %s (α0 negated)", m.mirrorOf.c_str());
            continue;
        }
        const auto it = pose->muscles.find(m.name);
        const MuscleActivation current =
            it == pose->muscles.end() ? MuscleActivation{} : it->second;
        float a = float(current.alpha0), b = float(current.beta0), r = float(current.r0);
        float sigma = float(current.sigma.value_or(m.sigma));
        const std::string what = m.name + " of " + key;
        auto set = [&](auto modify) {
            MuscleActivation v = current;
            modify(v);
            return makeSetActivation(key, m.name, v);
        };
        // A pose's slider edits that pose: the viewport shows it from the drag's start (not
        // the timeline's state, where the edit may not show at all).
        auto showEdited = [&] {
            if (ImGui::IsItemActivated() && (view_.source != FaceSource::Pose || compare_.showB))
                selectPose(key);
        };
        ImGui::PushItemWidth(-70.0f * float(scale_));
        changed = ui::sliderParameter("α0", &a, SliderParameter::Alpha0, "%.3f");
        continuousEdit("Change " + what + " α0", changed,
                       [&] { return set([&](MuscleActivation& v) { v.alpha0 = fromSlider(a); }); });
        showEdited();
        ui::tooltip(
            "α0: how far the muscle turns the face's surface sideways, in radians of longitude\n(+ "
            "towards the head's left); the point under its centre moves α0 / 2π, the bell of "
            "σ\naround it less");
        changed = ui::sliderParameter("β0", &b, SliderParameter::Beta0, "%.3f");
        continuousEdit("Change " + what + " β0", changed,
                       [&] { return set([&](MuscleActivation& v) { v.beta0 = fromSlider(b); }); });
        showEdited();
        ui::tooltip(
            "β0: how far the muscle moves the surface up (+) or down (−), in radians of "
            "latitude;\nthe point under its centre moves β0 / 2π");
        changed = ui::sliderParameter("r0", &r, SliderParameter::R0, "%.4f");
        continuousEdit("Change " + what + " r0", changed,
                       [&] { return set([&](MuscleActivation& v) { v.r0 = fromSlider(r); }); });
        showEdited();
        ui::tooltip(
            "r0: how far the muscle pushes the surface out (+) or pulls it in (−), in head "
            "units\n(the head's radius is about 1); the point under its centre moves r0 / 2π");
        changed = ui::sliderParameter("σ", &sigma, SliderParameter::Sigma,
                                      current.sigma ? "%.2f (pose)" : "%.2f (muscle)");
        continuousEdit("Change " + what + " σ", changed, [&] {
            return set([&](MuscleActivation& v) { v.sigma = fromSlider(sigma); });
        });
        showEdited();
        ui::tooltip(
            "σ: how wide the muscle's bell is, in steps of the control grid: larger moves more "
            "of\nthe face around its centre. (pose): this pose's own width; (muscle): the "
            "muscle's");
        ImGui::PopItemWidth();
        ImGui::TextDisabled("peak α %.4f  β %.4f  r %.5f", current.alpha0 / kTwoPi,
                            current.beta0 / kTwoPi, current.r0 / kTwoPi);
        if (it != pose->muscles.end()) {
            ImGui::SameLine();
            if (ui::smallButton("Reset")) push(makeResetMuscle(key, m.name));
            if (current.sigma) {
                ImGui::SameLine();
                if (ui::smallButton("σ = muscle's"))
                    push(set([&](MuscleActivation& v) { v.sigma.reset(); }));
            }
        }
        ImGui::Spacing();
    }
}

}  // namespace articula::editor
