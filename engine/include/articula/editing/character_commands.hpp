#pragma once
// The undoable edits of a character's setup (the editor's "New character from mesh" steps:
// Parts and Landmarks, docs/CHARACTER.md). They are Commands (command.hpp) on the same undo
// stack as the library's edits, so Edit > Undo walks both in the order they were made; they
// change the CharacterSetup they were made for (which must outlive them: the editor clears
// the history when it closes the character) and leave the library alone.
//
//     doc.beginGroup("Move landmark chin");                       // mouse down on a marker
//     doc.push(makeMoveLandmark(setup, "chin", hit));             // each frame of the drag
//     doc.push(makeSetSeam(setup, traced.seamUpper, traced.seamLower));  // on release
//     doc.endGroup();                                             // one undo step
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "articula/character/character_mesh.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/editing/command.hpp"

namespace articula {

struct CharacterSetup {
    std::vector<std::string> partNames;      // per primitive of the mesh (for messages)
    std::vector<character::PartRole> roles;  // per primitive of the mesh
    character::FaceLandmarks landmarks;      // in the fit space
    std::uint64_t revision = 0;              // bumped by every change and every undo
};

// Sets primitive `primitive`'s role. Refuses an index out of range and the role it has.
std::unique_ptr<Command> makeSetPartRole(CharacterSetup& setup, int primitive,
                                         character::PartRole role);

// Moves one named landmark (namedLandmarks' names: "eye_outer_left" ... "crown") to `point`.
// Coalesces with the next move of the same landmark and with a makeSetSeam right after it
// (one drag, one step). Refuses an unknown name, a point that is not finite, mouth corners on
// the wrong sides (the left corner at larger x than the right: the head's own left is +x),
// and a crown not above the chin.
std::unique_ptr<Command> makeMoveLandmark(CharacterSetup& setup, std::string name,
                                          glm::dvec3 point);

// Sets the lip seam (retraceSeam after a move). Refuses two rows of different lengths or of
// fewer than 3 points.
std::unique_ptr<Command> makeSetSeam(CharacterSetup& setup, std::vector<glm::dvec3> upper,
                                     std::vector<glm::dvec3> lower);

// "Re-detect": every landmark and the seam as findLandmarks found them.
std::unique_ptr<Command> makeRedetectLandmarks(CharacterSetup& setup,
                                               character::FaceLandmarks detected);

}  // namespace articula
