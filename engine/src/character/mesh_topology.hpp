#pragma once
// Connectivity of a primitive: its connected pieces (by shared vertex indices and by equal
// positions, since readers split vertices at UV seams).
#include <glm/vec3.hpp>
#include <vector>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

struct Piece {
    std::vector<std::uint32_t> vertices;
    glm::dvec3 centroid{0.0};
};

std::vector<Piece> connectedPieces(const CharacterPrimitive& p);

}  // namespace articula::character
