#pragma once
// File > New character from mesh…: `articula character fit` on a worker thread (the engine's
// fitCharacter: parts and landmarks found automatically), with its steps as progress and
// Cancel between them; the character file is written atomically when the fit succeeded.
#include <optional>
#include <string>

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
    // A refit (the character's Fit step): the mesh already read with the roles the user
    // confirmed and the landmarks as they were left, for fitCharacterFrom; none: fitCharacter
    // finds both.
    std::optional<character::CharacterMesh> mesh;
    character::FaceLandmarks landmarks;
};

// Its result is the fit's figures; step() names the fit's step under way.
class FitJob : public BackgroundJob<FitJobInput, character::FitFigures> {
  public:
    explicit FitJob(FitJobInput input);                                // starts the thread
    const character::FitFigures& figures() const { return result(); }  // after success
};

}  // namespace articula::editor
