#pragma once
// How far each face vertex of the character lies from its fitted head surface: the fit's
// figures (FitFigures) vertex by vertex, for a heat map of the fit and for framing its worst
// region. One measure for everyone: fitHead's figures (what `articula character fit` prints
// and the character file keeps), the editor's Fit tab and heat map all come from measureFit.
#include <glm/vec3.hpp>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/character/character_mesh.hpp"
#include "articula/character/face_fit.hpp"
#include "articula/surface/bspline_surface.hpp"

namespace articula::character {

struct FitDistances {
    // Per primitive of the mesh, per vertex: the distance in % of the head height, or -1 where
    // the vertex is not measured (not skin, the mouth interior, the eyes, outside the face):
    // the same vertices and the same distance FitFigures summarises.
    std::vector<std::vector<float>> percent;
    FitFigures figures;       // their mean, p95 and max (all 0 when no vertex is measured)
    double maxPercent = 0.0;  // figures.maxPercent
    glm::dvec3 worst{0.0};    // the vertex with the largest distance (fit space)
    // The middle and radius (fit space) of the worst region: the measured vertices within a
    // tenth of the head height of `worst` whose distance is over half the largest.
    glm::dvec3 worstCentre{0.0};
    double worstRadius = 0.0;
};

// The measure: the vertices `regions` calls the face or a lip (faceRegions of `landmarks`),
// taken into head space by `headToMesh`, their distance to `fitted` (head space) in the mesh's
// units, in % of the landmarks' head height. Throws CharacterError when the landmarks give no
// head height.
FitDistances measureFit(const CharacterMesh& mesh, const FaceRegions& regions,
                        const FaceLandmarks& landmarks, const BSplineSurface& fitted,
                        const Similarity& headToMesh);

// The character's fit as its file holds it (the library's head, headToMesh, the landmarks and
// the parts' roles, which win over `mesh`'s: loadCharacterMesh's mesh, its roles changed
// since or not). Its figures are the file's as long as the
// landmarks and roles are those the figures were measured with: whoever changes them without
// refitting calls remeasureFit. Throws CharacterError as measureFit.
FitDistances fitDistances(const CharacterFile& character, const CharacterMesh& mesh);

// The figures measured again after a fitted character's landmarks or roles changed without a
// refit (the editor's Landmarks and Parts steps, saved): the surface stays, the face region
// and the head height follow the landmarks, so the file's figures stay those of its heat map.
// Throws CharacterError as measureFit, changing
// nothing.
void remeasureFit(CharacterFile& character, const CharacterMesh& mesh);

}  // namespace articula::character
