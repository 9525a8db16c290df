#pragma once
// File > New character from mesh…: `articula character fit` on a worker thread (the engine's
// fitCharacter: parts and landmarks found automatically), with its steps as progress and
// Cancel between them; the character file is written atomically when the fit succeeded.
#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "articula/character/character_fit.hpp"
#include "articula/character/character_mesh.hpp"
#include "articula/character/face_fit.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/head/pose_library.hpp"

namespace articula::editor {

struct FitJobInput {
    std::string meshPath;       // the user's mesh (glTF / GLB / VRM, OBJ, FBX, DAE)
    std::string characterPath;  // where the character file goes
    PoseLibrary library;        // a copy: the library fitted to the mesh
    // The character's Fit step: the mesh already read with the roles the user confirmed and
    // the landmarks as they were left, for fitCharacterFrom (the result is kept for the editor,
    // nothing written); none: fitCharacter finds both and the file is written.
    std::optional<character::CharacterMesh> mesh;
    character::FaceLandmarks landmarks;
};

class FitJob {
  public:
    explicit FitJob(FitJobInput input);  // starts the thread
    ~FitJob();                           // cancels and waits
    FitJob(const FitJob&) = delete;
    FitJob& operator=(const FitJob&) = delete;

    void cancel() { cancel_ = true; }
    bool finished() const { return finished_; }
    double progress() const { return progress_; }
    std::string step() const;  // "fitting the surface"
    bool cancelled() const { return cancelled_; }
    std::string error() const;  // after finished(): "" on success and on cancel
    const character::FitFigures& figures() const { return figures_; }  // after success
    const FitJobInput& input() const { return input_; }
    // After a successful fit of a given mesh: the fitted character (moved out: once).
    std::optional<character::FittedCharacter>& fitted() { return fitted_; }

  private:
    void run();
    FitJobInput input_;
    std::atomic<bool> cancel_{false}, finished_{false}, cancelled_{false};
    std::atomic<double> progress_{0.0};
    mutable std::mutex mutex_;
    std::string step_, error_;
    character::FitFigures figures_;
    std::optional<character::FittedCharacter> fitted_;
    std::thread thread_;
};

}  // namespace articula::editor
