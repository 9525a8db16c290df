// File > New character from mesh…: the mesh chosen in the file dialog is fitted on a worker
// thread (jobs/fit_job) with the library open now; its progress window shows the step and
// Cancel; the character file goes next to the mesh (STEM.char.json, never over another file)
// and opens when the fit is done, with its figures in the status line.

#include <cstdio>
#include <filesystem>

#include "session/editor.hpp"
#include "ui/job_progress.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

bool Editor::startFit(const std::string& meshPath) {
    namespace fs = std::filesystem;
    if (fitJob_) {
        dialog_.error = "A fit is running already: wait for it or cancel it.";
        return false;
    }
    std::error_code ec;
    if (!fs::is_regular_file(meshPath, ec)) {
        dialog_.error = meshPath + ": no such file";
        return false;
    }
    const fs::path mesh(meshPath);
    fs::path out = mesh.parent_path() / (mesh.stem().string() + ".char.json");
    for (int k = 2; fs::exists(out, ec) && k < 1000; ++k)
        out = mesh.parent_path() / (mesh.stem().string() + "-" + std::to_string(k) + ".char.json");
    FitJobInput input;
    input.meshPath = meshPath;
    input.characterPath = out.string();
    input.library = doc_.library();
    fitJob_ = std::make_unique<FitJob>(std::move(input));
    setStatus("Fitting " + meshPath + "…");
    return true;
}

void Editor::pollFitJob() {
    if (!fitJob_ || !fitJob_->finished()) return;
    const std::unique_ptr<FitJob> job = std::move(fitJob_);
    const std::string& mesh = job->input().meshPath;
    if (!job->error().empty()) {
        showError("Cannot fit " + std::filesystem::path(mesh).filename().string(), job->error());
        return;
    }
    if (job->cancelled()) {
        setStatus("Cancelled the fit of " + mesh + " (nothing written)");
        return;
    }
    const std::string path = job->input().characterPath;
    const character::FitFigures f = job->figures();
    if (job->input().mesh) {  // a refit: the file holds the document's library and setup
        auto reopen = [this, path, f] {
            if (!openCharacter(path)) return;
            char figures[160];
            std::snprintf(figures, sizeof figures,
                          ": fit mean %.2f %%, p95 %.2f %%, max %.2f %% of the head height",
                          f.meanPercent, f.p95Percent, f.maxPercent);
            setStatus("Refitted " + path + figures);
            panelRequest_ = Panel::Fit;
        };
        // Edited (or another document opened) while it ran: ask before dropping that.
        if (refitFrom_ == std::make_tuple(documentSerial_, doc_.revision()))
            reopen();
        else
            guardUnsaved("opening the refitted character", reopen);
        return;
    }
    guardUnsaved("opening the new character", [this, path, f] {
        if (!openCharacter(path)) return;
        char figures[160];
        std::snprintf(figures, sizeof figures,
                      ": fit mean %.2f %%, p95 %.2f %%, max %.2f %% of the head height",
                      f.meanPercent, f.p95Percent, f.maxPercent);
        setStatus("New character " + path + figures);
    });
}

void Editor::drawFitProgress() {
    if (!fitJob_) return;
    if (ui::jobProgressWindow("Fit", float(scale_), fitJob_->input().meshPath, fitJob_->progress(),
                              fitJob_->step()))
        fitJob_->cancel();
}

}  // namespace articula::editor
