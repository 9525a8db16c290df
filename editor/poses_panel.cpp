// The poses panel: the library's keys with the alphabet's coverage, pose management (new,
// rename, delete, copy/paste, record the current face, compare), and the pose inspector with
// α0/β0/r0/σ sliders for every muscle and the live mouth read-outs.

#include <imgui.h>
// imgui_stdlib.h needs imgui.h first.
#include <imgui_stdlib.h>

#include <cmath>

#include "articula/editing/library_commands.hpp"
#include "articula/library/pose_coverage.hpp"
#include "editor.hpp"
#include "widgets.hpp"

namespace articula::editor {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
// Slider ranges (Ctrl+click a slider to type any value).
constexpr float kAngleRange = 1.0f;    // α0, β0 in radians
constexpr float kRadialRange = 0.25f;  // r0 in head units
constexpr float kSigmaMin = 0.2f, kSigmaMax = 8.0f;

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

    const Pose* sel = selectedPose();
    if (ui::button("New…")) {
        newPoseKey_.clear();
        newPoseOpening_ = true;
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!sel);
    if (ui::button("Rename…")) {
        renameBuffer_ = selectedPose_;
        renameOpening_ = true;
    }
    ImGui::SameLine();
    if (ui::button("Delete")) {
        const int index = lib.poseIndex(selectedPose_);
        if (push(makeDeletePose(selectedPose_))) {
            const PoseLibrary& after = doc_.library();
            if (!after.poses.empty())
                selectPose(after
                               .poses[std::min<std::size_t>(std::max(0, index - 1),
                                                            after.poses.size() - 1)]
                               .key);
        }
    }
    ImGui::EndDisabled();
    ImGui::BeginDisabled(!sel);
    if (ui::button("Copy")) {
        clipboard_ = sel->muscles;
        clipboardFrom_ = sel->key;
        setStatus("Copied pose " + sel->key);
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!clipboard_);
    if (ui::button("Paste") && clipboard_) {
        if (push(makePastePose(selectedPose_, *clipboard_)))
            setStatus("Pasted pose " + clipboardFrom_ + " onto " + selectedPose_);
    }
    ImGui::EndDisabled();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ui::button("Record face as…")) {
        recordKey_ = selectedPose_;
        if (source_ == FaceSource::Timeline && timeline_) {
            const TimedSound& t = timeline_->sounds()[timeline_->soundAt(playhead_)];
            if (t.sound.kind == Sound::Kind::Letter) recordKey_ = t.sound.key;
        }
        recordOpening_ = true;
    }

    // Compare: A/B toggle or onion skin against another pose.
    {
        ui::Scope compare("compare");
        ImGui::TextUnformatted("Compare");
        ImGui::SameLine();
        if (ui::radioButton("Off", compare_ == CompareMode::Off)) compare_ = CompareMode::Off;
        ImGui::SameLine();
        if (ui::radioButton("A/B", compare_ == CompareMode::AB)) compare_ = CompareMode::AB;
        ImGui::SameLine();
        if (ui::radioButton("Onion", compare_ == CompareMode::Onion)) compare_ = CompareMode::Onion;
        if (compare_ != CompareMode::Off) {
            ImGui::SetNextItemWidth(-1);
            if (ImGui::BeginCombo("##with", compareKey_.empty() ? "with…" : compareKey_.c_str())) {
                for (const Pose& p : lib.poses)
                    if (ui::selectable(p.key.c_str(), p.key == compareKey_)) compareKey_ = p.key;
                ImGui::EndCombo();
            }
            ui::record("with", "combo", compareKey_);
            if (compare_ == CompareMode::AB && !compareKey_.empty()) {
                if (ui::checkbox("Show B", &showB_)) source_ = FaceSource::Pose;
            }
        }
    }
    ImGui::Separator();

    ui::beginChild("pose list", {0, 0}, false);
    for (const Pose& p : lib.poses) {
        const bool selected = p.key == selectedPose_;
        if (ui::selectable(p.key.c_str(), selected, 0, {40 * s, 0})) selectPose(p.key);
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
    if (newPoseOpening_) {
        ImGui::OpenPopup("New pose");
        newPoseOpening_ = false;
    }
    if (ui::beginPopup("New pose")) {
        openModal_ = "New pose";
        ImGui::TextUnformatted("Key (a letter, a phoneme or a name):");
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        const bool enter = ui::inputText("Key", &newPoseKey_, ImGuiInputTextFlags_EnterReturnsTrue);
        if (ui::button("Add") || enter) {
            Pose p;
            p.key = newPoseKey_;
            if (push(makeAddPose(p))) {
                selectPose(p.key);
                ImGui::CloseCurrentPopup();
            }
        }
        ui::endPopup();
    }
    if (renameOpening_) {
        ImGui::OpenPopup("Rename pose");
        renameOpening_ = false;
    }
    if (ui::beginPopup("Rename pose")) {
        openModal_ = "Rename pose";
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        const bool enter =
            ui::inputText("New key", &renameBuffer_, ImGuiInputTextFlags_EnterReturnsTrue);
        if (ui::button("Rename") || enter) {
            if (push(makeRenamePose(selectedPose_, renameBuffer_))) {
                selectedPose_ = renameBuffer_;
                ImGui::CloseCurrentPopup();
            }
        }
        ui::endPopup();
    }
}

void Editor::drawRecordPopup() {
    if (recordOpening_ && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Record face");
        recordOpening_ = false;
    }
    if (!ui::beginPopup("Record face")) return;
    openModal_ = "Record face";
    ImGui::TextUnformatted("Assign the face as it stands now to the letter:");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ui::inputText("Letter", &recordKey_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ui::button("Record") || enter) {
        const PoseLibrary& lib = doc_.library();
        std::unique_ptr<Command> command;
        if (source_ == FaceSource::Timeline && timeline_) {
            ensureField();
            if (field_) command = makeRecordFaceAsPose(lib, recordKey_, currentAmplitudes());
        } else if (const Pose* p = shownPose()) {
            command = makeRecordFaceAsPose(recordKey_, p->muscles);
        }
        if (command && push(std::move(command))) {
            setStatus("Recorded the face as " + recordKey_);
            selectPose(recordKey_);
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
        changed = ui::sliderFloat("Duration", &d, 0.02f, 1.0f, "%.3f s");
        continuousEdit("Change duration of " + key, changed,
                       [&] { return makeSetPoseDuration(key, double(d)); });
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
        ImGui::PushStyleColor(ImGuiCol_Text, k == selectedMuscle_
                                                 ? ImVec4(1.0f, 0.9f, 0.3f, 1.0f)
                                                 : ImGui::GetStyleColorVec4(ImGuiCol_Text));
        if (ui::selectable(m.name.c_str(), k == selectedMuscle_)) selectedMuscle_ = k;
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
        ImGui::PushItemWidth(-70.0f * float(scale_));
        changed = ui::sliderFloat("α0", &a, -kAngleRange, kAngleRange, "%.3f");
        continuousEdit("Change " + what + " α0", changed,
                       [&] { return set([&](MuscleActivation& v) { v.alpha0 = a; }); });
        changed = ui::sliderFloat("β0", &b, -kAngleRange, kAngleRange, "%.3f");
        continuousEdit("Change " + what + " β0", changed,
                       [&] { return set([&](MuscleActivation& v) { v.beta0 = b; }); });
        changed = ui::sliderFloat("r0", &r, -kRadialRange, kRadialRange, "%.4f");
        continuousEdit("Change " + what + " r0", changed,
                       [&] { return set([&](MuscleActivation& v) { v.r0 = r; }); });
        changed = ui::sliderFloat("σ", &sigma, kSigmaMin, kSigmaMax,
                                  current.sigma ? "%.2f (pose)" : "%.2f (muscle)");
        continuousEdit("Change " + what + " σ", changed,
                       [&] { return set([&](MuscleActivation& v) { v.sigma = sigma; }); });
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
