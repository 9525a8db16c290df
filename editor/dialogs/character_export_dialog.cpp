// Export > Character with visemes… (character_export_job.hpp): the options of `articula export
// --character` under the file dialog's list, the job started on Export, its progress window
// with Cancel, and the status line when it ends.

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "session/editor.hpp"
#include "ui/job_progress.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

std::string Editor::characterExportExtension() const {
    if (!character_) return ".glb";
    std::string ext = std::filesystem::path(character_->meshPath()).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".vrm" || ext == ".gltf" ? ext : ".glb";
}

float Editor::characterExportOptionsHeight() const {
    if (dialog_.mode != FileDialogMode::ExportCharacter) return 0.0f;
    return 2.0f * ImGui::GetFrameHeightWithSpacing();
}

void Editor::drawCharacterExportOptions() {
    CharacterExportSettings& s = characterExport_;
    ui::checkbox("Oculus", &s.oculus);
    ImGui::SameLine();
    ui::checkbox("VRChat", &s.vrchat);
    ImGui::SameLine();
    ui::checkbox("Poses", &s.poses);
    ImGui::SameLine();
    ui::checkbox("ARKit mouth", &s.arkitMouth);
    ui::checkbox("The phrase's animation", &s.animation);
    ImGui::SameLine();
    ui::checkbox("Replace targets", &s.replace);
    ImGui::SameLine();
    ui::checkbox("Compress (meshopt)", &s.meshopt);
}

bool Editor::exportCharacter(const std::string& path) {
    if (!character_) {
        dialog_.error = "No character is open.";
        return false;
    }
    if (characterJob_) {
        dialog_.error = "The character is being exported already: wait for it or cancel it.";
        return false;
    }
    const CharacterExportSettings& s = characterExport_;
    if (!s.oculus && !s.vrchat && !s.poses && !s.arkitMouth) {
        dialog_.error = "Choose at least one set of visemes.";
        return false;
    }
    CharacterExportInput input;
    if (s.animation) {
        input.phrase = exportPhrase(&dialog_.error);
        if (!input.phrase) return false;
    }
    input.character = character_->file();
    input.character.library = doc_.library();  // as it is now, unsaved edits included
    input.characterPath = character_->path();
    input.output = path;
    input.settings = s;
    characterJob_ = std::make_unique<CharacterExportJob>(std::move(input));
    setStatus("Exporting " + path + "…");
    return true;
}

void Editor::pollCharacterExportJob() {
    if (!characterJob_ || !characterJob_->finished()) return;
    const std::unique_ptr<CharacterExportJob> job = std::move(characterJob_);
    if (!job->error().empty())
        showError("Export of " + job->output() + " failed", job->error());
    else if (job->cancelled())
        setStatus("Cancelled the export of " + job->output() + " (nothing written)");
    else {
        setStatus("Wrote " + job->output() + " (" + job->summary() + ")");
        rememberExportDirectory(job->output());
    }
}

void Editor::drawCharacterExportProgress() {
    if (!characterJob_) return;
    if (ui::jobProgressWindow("Export character", float(scale_), characterJob_->output(),
                              characterJob_->progress()))
        characterJob_->cancel();
}

}  // namespace articula::editor
