#pragma once
// File > New character from mesh…: `articula character fit` on a worker thread (the engine's
// fitCharacter: parts and landmarks found automatically), with its steps as progress and
// Cancel between them; the character file is written atomically when the fit succeeded (a
// mesh given: the fitted character is handed back to the editor instead).
#include <optional>
#include <string>

#include "articula/character/character_fit.hpp"
#include "articula/character/character_mesh.hpp"
#include "articula/character/face_fit.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/head/pose_library.hpp"
#include "jobs/background_job.hpp"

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

// What a fit hands back: its figures and, when the job was given a mesh (the editor's steps),
// the fitted character itself, which the editor applies as one undo step and saves.
struct FitJobResult {
    character::FitFigures figures;
    std::optional<character::FittedCharacter> fitted;
};

// step() names the fit's step under way.
class FitJob : public BackgroundJob<FitJobInput, FitJobResult> {
  public:
    explicit FitJob(FitJobInput input);                                        // starts the thread
    const character::FitFigures& figures() const { return result().figures; }  // after success
};

}  // namespace articula::editor
