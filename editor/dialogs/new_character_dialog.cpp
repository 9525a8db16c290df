// File > New character from mesh…: the mesh chosen in the file dialog is read on a worker
// thread (startCharacterRead, its window with Cancel), its parts and landmarks found, and shown as
// a character not fitted yet (CharacterDocument::fromMesh) for the Parts and Landmarks steps; Fit
// (the Fit tab) then fits it on a worker thread (jobs/fit_job) with the library open, its progress
// window showing the step and Cancel. The fit is one undo step (fit_character_command.hpp) and is
// written at once next to the mesh (STEM.char.json, never over another file), with its figures in
// the status line.

#include <cstdio>
#include <filesystem>

#include "session/editor.hpp"
#include "session/fit_character_command.hpp"
#include "ui/job_progress.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

bool Editor::startFit(const std::string& meshPath) {
    namespace fs = std::filesystem;
    if (fitJob_ || readJob_) {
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
    const PoseLibrary library = doc_.library();
    guardUnsaved("making a new character", [this, meshPath, out, library] {
        if (readJob_ || fitJob_) return;
        readJob_ = startCharacterRead({meshPath, out.string(), library});
        readFrom_ = {documentSerial_, doc_.revision()};
        setStatus("Reading " + meshPath + "…");
    });
    return true;
}

void Editor::pollCharacterRead() {
    if (!readJob_ || !readJob_->finished()) return;
    const std::unique_ptr<CharacterReadJob> job = std::move(readJob_);
    const std::string& meshPath = job->input().meshPath;
    if (job->cancelled()) {
        setStatus("Cancelled reading " + meshPath + " (nothing changed)");
        return;
    }
    if (!job->error().empty()) {
        showError("Cannot read " + std::filesystem::path(meshPath).filename().string(),
                  job->error());
        return;
    }
    // Unsaved changes were settled before the read began; anything edited since would be lost.
    if (readFrom_ != std::make_tuple(documentSerial_, doc_.revision())) {
        showError("The mesh was not opened",
                  "The library changed while " + meshPath +
                      " was being read. Choose File > New character from mesh… again.");
        return;
    }
    // The new character's document: the library to fit, its file still to be written (the
    // first Fit saves it there).
    adoptDocument(Document(job->input().library, job->input().characterPath));
    character_ = job->takeResult();
    panelRequest_ = Panel::Parts;
    frameFace();
    const std::string found =
        character_->detectError().empty()
            ? "the landmarks were found"
            : "the landmarks were NOT found (place them by hand in the Landmarks step)";
    setStatus("Read " + meshPath + ": " + std::to_string(character_->setup().roles.size()) +
              " parts, " + found + ". Confirm the parts and the landmarks, then Fit.");
}

void Editor::drawCharacterReadProgress() {
    if (!readJob_) return;
    if (ui::jobProgressWindow("Read mesh", float(scale_), readJob_->input().meshPath,
                              readJob_->progress(), readJob_->step()))
        readJob_->cancel();
}

bool Editor::startCharacterFit() {
    if (fitJob_ || !character_) return false;
    std::string why;
    if (!characterFittable(&why)) {
        setStatus(why);
        return false;
    }
    FitJobInput input;
    input.meshPath = character_->meshPath();
    input.characterPath = character_->path();
    input.library = doc_.library();
    input.mesh = character_->setupMesh();
    input.mesh->path = character_->meshPath();
    input.landmarks = character_->setup().landmarks;
    fitJob_ = std::make_unique<FitJob>(std::move(input));
    refitFrom_ = {documentSerial_, doc_.revision()};
    setStatus((character_->fitted() ? "Refitting " : "Fitting ") + character_->meshPath() + "…");
    return true;
}

bool Editor::characterFittable(std::string* why) const {
    if (!character_) return cannotRun(why, "No character is open.");
    if (fitJob_) return cannotRun(why, "A fit is running.");
    const CharacterSetup& setup = character_->setup();
    bool skin = false;
    for (const auto role : setup.roles) skin = skin || role == character::PartRole::Skin;
    if (!skin) return cannotRun(why, "No part is skin: give the face its role in the Parts step.");
    if (setup.landmarks.seamUpper.size() < 3)
        return cannotRun(why,
                         "There is no lip seam: place the mouth corners on the mouth's opening "
                         "in the Landmarks step (the seam is traced between them).");
    if (!(setup.landmarks.headHeight() > 0))
        return cannotRun(why, "The crown must lie above the chin (the Landmarks step).");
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
        setStatus("Cancelled the fit of " + mesh + " (nothing changed)");
        return;
    }
    const character::FitFigures f = job->figures();
    if (!job->result().fitted || !character_) return;
    // The fit was made from the document as it was when it started: edited since (or another
    // document opened), its result would undo those edits.
    if (refitFrom_ != std::make_tuple(documentSerial_, doc_.revision())) {
        showError("The fit was not applied",
                  "The library or the character's parts and landmarks changed while the fit "
                  "ran, so its result would lose those changes. Fit again.");
        return;
    }
    const bool refit = character_->fitted();
    character::FittedCharacter fitted = std::move(*job->takeResult().fitted);
    PoseLibrary library = fitted.file.library;
    CharacterDocument::Fit fit = CharacterDocument::makeFit(
        std::move(fitted.file), std::move(fitted.mesh), character_->meshPath());
    if (doc_.inGroup()) doc_.endGroup();
    if (!push(makeFitCharacter(*character_, refit ? "Refit the character" : "Fit the character",
                               std::move(library), std::move(fit))))
        return;
    // Written at once, as `character fit` writes it: the fit is the character file.
    const std::string err = saveCharacterAs(character_->path());
    char figures[160];
    std::snprintf(figures, sizeof figures,
                  ": fit mean %.2f %%, p95 %.2f %%, max %.2f %% of the head height", f.meanPercent,
                  f.p95Percent, f.maxPercent);
    if (!err.empty()) {
        showError("Cannot save " + character_->path(), err);
        return;
    }
    setStatus((refit ? "Refitted " : "Fitted ") + character_->path() + figures);
    panelRequest_ = Panel::Fit;
}

void Editor::drawFitProgress() {
    if (!fitJob_) return;
    if (ui::jobProgressWindow("Fit", float(scale_), fitJob_->input().meshPath, fitJob_->progress(),
                              fitJob_->step()))
        fitJob_->cancel();
}

}  // namespace articula::editor
