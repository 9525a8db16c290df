#pragma once
// How far each face vertex of the character lies from its fitted head surface: the fit's
// figures (FitFigures) vertex by vertex, for a heat map of the fit and for framing its worst
// region.
#include <glm/vec3.hpp>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/character/character_mesh.hpp"

namespace articula::character {

struct FitDistances {
    // Per primitive of the mesh, per vertex: the distance in % of the head height, or -1 where
    // the vertex is not measured (not skin, the mouth interior, the eyes, outside the face):
    // the same vertices and the same distance FitFigures summarises.
    std::vector<std::vector<float>> percent;
    double maxPercent = 0.0;
    glm::dvec3 worst{0.0};  // the vertex with the largest distance (fit space)
    // The middle and radius (fit space) of the worst region: the measured vertices within a
    // tenth of the head height of `worst` whose distance is over half the largest.
    glm::dvec3 worstCentre{0.0};
    double worstRadius = 0.0;
};

// Throws CharacterError when the landmarks give no head height.
FitDistances fitDistances(const CharacterFile& character, const CharacterMesh& mesh);

}  // namespace articula::character
