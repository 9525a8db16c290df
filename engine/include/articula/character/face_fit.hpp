#pragma once
// Fitting the library's head surface to the character's face (docs/CHARACTER.md, "Fit"):
// a similarity on the landmarks maps the character into the head's own space, a smooth warp
// moves the default net's landmarks onto the face's, then a least-squares fit of the control
// points to the face's vertices (with a smoothness term, the orders and the closure kept:
// closed in u, open in v), the mouth interior and the eyes left out, the surface's lip contact
// rows pinned to the mesh's lip seam.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "articula/character/character_mesh.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/head/head_model.hpp"

namespace articula::character {

// mesh = scale * rotation * head + translation (rotation proper: det = +1).
struct Similarity {
    double scale = 1.0;
    glm::dmat3 rotation{1.0};
    glm::dvec3 translation{0.0};
    glm::dvec3 toMesh(const glm::dvec3& head) const;
    glm::dvec3 toHead(const glm::dvec3& mesh) const;
    glm::dvec3 deltaToMesh(const glm::dvec3& headDelta) const;  // scale * rotation * d
};

// Distances from the face's vertices to the fitted surface, in % of the head height (crown
// to chin).
struct FitFigures {
    double meanPercent = 0.0, p95Percent = 0.0, maxPercent = 0.0;
    double headHeight = 0.0;  // in the mesh's units
    int samples = 0;          // face vertices measured
};

struct FitResult {
    HeadModel head;  // in head space (the template's units), landmarks' (u, v) kept
    Similarity headToMesh;
    FitFigures figures;
};

// Which skin vertices are the face (fitted, measured), the mouth interior and the lips.
// Vertex k of primitive p is regions.of[p][k].
enum class FaceRegion : unsigned char { Outside, Face, UpperLip, LowerLip, MouthInterior, Eye };
struct FaceRegions {
    std::vector<std::vector<FaceRegion>> of;  // per primitive, per vertex
    std::vector<std::vector<float>> falloff;  // per primitive, per vertex: 1 in the face, 0 outside
};
FaceRegions faceRegions(const CharacterMesh& mesh, const FaceLandmarks& landmarks);

// Fits `templateHead` (the library's head: its landmarks' (u, v) say where the face is on the
// net) to the skin. Throws CharacterError when the landmarks are degenerate.
FitResult fitHead(const CharacterMesh& mesh, const FaceLandmarks& landmarks,
                  const FaceRegions& regions, const HeadModel& templateHead);

}  // namespace articula::character
