// Export glTF / OBJ (mesh_export_job.hpp): the options under the file dialog's list, the job
// started on Export, its progress window with Cancel, and the status line when it ends.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "jobs/mesh_export_job.hpp"
#include "session/editor.hpp"
#include "ui/job_progress.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

void Editor::prepareMeshExport(FileDialogMode mode) {
    MeshExportSettings& s = meshExport_;
    if (mode == FileDialogMode::ExportObj) {
        s.format = MeshFormat::Obj;
        s.objAtTime = playback_.timeline.has_value();
        s.objTime = playback_.playhead;
        if (!doc_.library().findPose(s.objPose) && !doc_.library().poses.empty())
            s.objPose = doc_.library().poses.front().key;
    } else if (s.format == MeshFormat::Obj) {
        s.format = MeshFormat::Glb;
    }
}

float Editor::meshExportOptionsHeight() const {
    if (dialog_.mode != FileDialogMode::ExportGltf && dialog_.mode != FileDialogMode::ExportObj)
        return 0.0f;
    return 2.0f * ImGui::GetFrameHeightWithSpacing();
}

void Editor::drawMeshExportOptions() {
    MeshExportSettings& s = meshExport_;
    if (dialog_.mode == FileDialogMode::ExportGltf) {
        const MeshFormat before = s.format;
        if (ui::radioButton("glb (binary)", s.format == MeshFormat::Glb))
            s.format = MeshFormat::Glb;
        ImGui::SameLine();
        if (ui::radioButton("gltf (JSON)", s.format == MeshFormat::Gltf))
            s.format = MeshFormat::Gltf;
        if (s.format != before) {  // the path's extension follows the format
            std::filesystem::path p(dialog_.path);
            if (p.extension() == ".glb" || p.extension() == ".gltf")
                dialog_.path = p.replace_extension(meshFormatExtension(s.format)).string();
        }
        ImGui::SameLine();
        if (s.bake) ImGui::BeginDisabled();  // baked targets are frames, not poses
        ui::checkbox("All poses", &s.allPoses);
        if (s.bake) ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip(
                "A morph target for every pose of the library, not only the used ones");
        ImGui::SameLine();
        ui::checkbox("Bake frames", &s.bake);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("One exact morph target per frame instead of one per pose");
        ImGui::SetNextItemWidth(160.0f * float(scale_));
        ui::inputDouble("fps (bake, dominance)", &s.fps, 1.0, "%.0f");
        s.fps = std::clamp(std::isfinite(s.fps) ? s.fps : 30.0, 1.0, 1000.0);
        return;
    }
    if (ui::radioButton("At a pose", !s.objAtTime)) s.objAtTime = false;
    ImGui::SameLine();
    if (!playback_.timeline) ImGui::BeginDisabled();
    if (ui::radioButton("At a time of the phrase", s.objAtTime)) s.objAtTime = true;
    if (!playback_.timeline) {
        ImGui::EndDisabled();
        s.objAtTime = false;
    }
    const PoseLibrary& lib = doc_.library();
    ImGui::SetNextItemWidth(240.0f * float(scale_));
    if (!s.objAtTime) {
        std::vector<const char*> keys;
        int current = -1;
        for (const Pose& p : lib.poses) {
            if (p.key == s.objPose) current = int(keys.size());
            keys.push_back(p.key.c_str());
        }
        if (ui::combo("Pose", &current, keys.data(), int(keys.size())) && current >= 0)
            s.objPose = keys[current];
    } else {
        float t = float(s.objTime);
        if (ui::sliderFloat("Time (s)", &t, 0.0f, float(playback_.timeline->duration())))
            s.objTime = t;
    }
}

bool Editor::exportMesh(const std::string& path) {
    if (meshJob_) {
        dialog_.error = "An export is running already: wait for it or cancel it.";
        return false;
    }
    const bool speaks = meshExport_.format != MeshFormat::Obj || meshExport_.objAtTime;
    std::optional<ExportPhrase> phrase = exportPhrase(speaks ? &dialog_.error : nullptr);
    if (!phrase && speaks) return false;
    MeshExportInput input;
    input.library = doc_.library();  // the library as it is now, unsaved edits included
    if (phrase) input.phrase = std::move(*phrase);
    input.output = path;
    input.settings = meshExport_;
    meshJob_ = std::make_unique<MeshExportJob>(std::move(input));
    setStatus("Exporting " + path + "…");
    return true;
}

void Editor::pollMeshExportJob() {
    if (!meshJob_ || !meshJob_->finished()) return;
    const std::unique_ptr<MeshExportJob> job = std::move(meshJob_);
    if (!job->error().empty())
        showError("Export of " + job->output() + " failed", job->error());
    else if (job->cancelled())
        setStatus("Cancelled the export of " + job->output() + " (nothing written)");
    else {
        setStatus("Wrote " + job->output() + " (" + job->summary() + ")");
        rememberExportDirectory(job->output());
    }
}

void Editor::drawMeshExportProgress() {
    if (!meshJob_) return;
    if (ui::jobProgressWindow("Export mesh", float(scale_), meshJob_->output(),
                              meshJob_->progress()))
        meshJob_->cancel();
}

}  // namespace articula::editor
