#pragma once
// The skin primitives as one graph: vertices of equal position welded (readers split them at
// UV and material seams), edges from the triangles, lengths in the fit space.
#include <glm/vec3.hpp>
#include <vector>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

class SkinGraph {
  public:
    explicit SkinGraph(const CharacterMesh& mesh);
    std::size_t nearest(const glm::dvec3& p) const;  // welded vertex closest to p
    // Dijkstra from a to b, giving up past `limit` (returns limit then).
    double shortestPath(std::size_t a, std::size_t b, double limit) const;

  private:
    std::vector<glm::dvec3> points_;
    std::vector<std::vector<std::size_t>> next_;
};

}  // namespace articula::character
