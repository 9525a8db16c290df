#pragma once
// The face's landmarks on a character's skin, found automatically or read from a file
// (docs/CHARACTER.md, "Landmarks"). All points are in the fit space (character_mesh.hpp).
#include <array>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

struct FaceLandmarks {
    // The head's own left is +x of the head frame (the viewer's right), as in MODEL.md.
    glm::dvec3 eyeOuterLeft{}, eyeInnerLeft{}, eyeInnerRight{}, eyeOuterRight{};
    glm::dvec3 mouthCornerLeft{}, mouthCornerRight{};
    glm::dvec3 upperLip{}, lowerLip{};  // outer midpoints of the lips
    glm::dvec3 noseTip{}, chin{};
    glm::dvec3 crown{};  // the top of the head (for the head height)
    // The lip seam from the right corner to the left, on the lips' contact edges: upper and
    // lower edge, the same count each (the mouth's opening at rest lies between them).
    std::vector<glm::dvec3> seamUpper, seamLower;
    double headHeight() const;  // crown to chin
};

// The landmarks by name, in one order ("eye_outer_left", ..., "chin", "crown"), for printing
// and for the landmarks file.
std::vector<std::pair<std::string, glm::dvec3>> namedLandmarks(const FaceLandmarks&);
// The same points to fill in, in the same order (readers of files that hold them).
std::array<glm::dvec3*, 11> landmarkPoints(FaceLandmarks& landmarks);

// Finds the face on the skin primitives (role Skin) of `mesh`: the lip seam is the boundary
// loop of the mouth opening (an open mouth) in front of the head; the corners are its ends;
// the nose tip the most forward point above it; the chin the most forward point below; the
// eyes the openings (or eye parts) above the nose. Throws CharacterError naming the mesh and
// saying what was not found (no skin, no mouth opening, sealed lips: "the lips are one
// surface ...") and what to do (--landmarks FILE, --part NAME=skin).
FaceLandmarks findLandmarks(const CharacterMesh& mesh);

// Traces the lip seam again between the landmarks' mouth corners and lips (after they were
// moved by hand), as findLandmarks and readLandmarksFile do. Throws CharacterError when the
// mesh has no skin.
void retraceSeam(const CharacterMesh& mesh, FaceLandmarks& landmarks);

// True when the skin has no mouth opening at all although a face is there (the lips are fused
// into one surface): the fit refuses such a mesh (docs/CHARACTER.md, "Sealed mouths").
bool mouthSealed(const CharacterMesh& mesh, const FaceLandmarks& landmarks);

// A landmarks file: JSON {"eye_outer_left": [x, y, z], ...} with every name of
// namedLandmarks but the seam, which is found between the given corners. Keys may be given
// partially: missing ones are taken from `found` when it is given, else an error. Throws
// CharacterError "<file>: /<key>: ..." on bad input.
FaceLandmarks readLandmarksFile(const std::string& path, const CharacterMesh& mesh,
                                const FaceLandmarks* found);

}  // namespace articula::character
