// The library's own properties (name, author, licence, language, alphabet, durations, pauses,
// what unknown letters do) and its aliases, edited through makeSetLibraryMetadata / aliases.
#include <imgui.h>

#include "articula/editing/library_commands.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

void Editor::drawLibraryInfo() {
    const PoseLibrary& lib = doc_.library();
    const LibraryMetadata current = metadataOf(lib);
    LibraryMetadata m = current;
    ImGui::PushItemWidth(-115.0f * float(scale_));
    // Each field is one undo step per edit session (typing, or one drag).
    auto field = [&](const char* label, std::string* value) {
        const bool changed = ui::inputText(label, value);
        continuousEdit(std::string("Change library ") + label, changed,
                       [&] { return makeSetLibraryMetadata(m); });
    };
    field("Name", &m.name);
    field("Author", &m.author);
    field("Licence", &m.license);
    field("Language", &m.language);
    field("Alphabet", &m.alphabet);
    auto seconds = [&](const char* label, double* value, SliderParameter p, double softMax) {
        float v = float(*value);
        const bool changed =
            ui::sliderWidening(label, &v, {softRange(p).min, softMax}, hardLimit(p), "%.3f s");
        if (changed) *value = fromSlider(v);
        continuousEdit(std::string("Change ") + label, changed,
                       [&] { return makeSetLibraryMetadata(m); });
    };
    seconds("Sound", &m.defaultDuration, SliderParameter::PoseDuration, 1.0);
    seconds("Word pause", &m.pauses.word, SliderParameter::Pause, 1.0);
    seconds("Comma pause", &m.pauses.comma, SliderParameter::Pause, 2.0);
    seconds("Sentence pause", &m.pauses.sentence, SliderParameter::Pause, 2.0);
    ImGui::PopItemWidth();

    ImGui::TextUnformatted("Letters without a pose:");
    if (ui::radioButton("skipped", m.unknown == UnknownPolicy::Skip)) {
        m.unknown = UnknownPolicy::Skip;
        push(makeSetLibraryMetadata(m));
    }
    ImGui::SameLine();
    if (ui::radioButton("spoken as", m.unknown == UnknownPolicy::Fallback)) {
        m.unknown = UnknownPolicy::Fallback;
        if (m.fallbackPose.empty()) m.fallbackPose = kRestPoseKey;
        push(makeSetLibraryMetadata(m));
    }
    if (m.unknown == UnknownPolicy::Fallback) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(80.0f * float(scale_));
        if (ImGui::BeginCombo("##fallback", m.fallbackPose.c_str())) {
            for (const Pose& p : lib.poses)
                if (ui::selectable(p.key.c_str(), p.key == m.fallbackPose)) {
                    m.fallbackPose = p.key;
                    push(makeSetLibraryMetadata(m));
                }
            ImGui::EndCombo();
        }
        ui::record("fallback", "combo", m.fallbackPose);
    }

    ImGui::Separator();
    ImGui::Text("Aliases (letter → pose): %zu", lib.aliases.size());
    ui::Scope aliases("aliases");
    std::string remove;
    for (const auto& [letter, key] : lib.aliases) {
        ui::Scope row(letter);
        ImGui::Text("%s → %s", letter.c_str(), key.c_str());
        ImGui::SameLine();
        if (ui::smallButton("×")) remove = letter;
    }
    if (!remove.empty()) push(makeRemoveAlias(remove));
    ImGui::SetNextItemWidth(50.0f * float(scale_));
    ui::inputText("##letter", &info_.aliasLetter);
    ImGui::SameLine();
    ImGui::TextUnformatted("→");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(50.0f * float(scale_));
    ui::inputText("##pose", &info_.aliasPose);
    ImGui::SameLine();
    if (ui::button("Add alias") && push(makeSetAlias(info_.aliasLetter, info_.aliasPose))) {
        info_.aliasLetter.clear();
        info_.aliasPose.clear();
    }
    ImGui::Separator();
    ImGui::TextDisabled("Head: %d × %d control points, order %d × %d", lib.head.spec.nu,
                        lib.head.spec.nv, lib.head.spec.orderU, lib.head.spec.orderV);
}

}  // namespace articula::editor
