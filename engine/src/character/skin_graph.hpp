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
    // The welded vertex of vertex k of primitive p (a skin primitive).
    std::size_t id(std::size_t p, std::size_t k) const { return ids_[p][k]; }
    std::size_t size() const { return points_.size(); }
    const glm::dvec3& point(std::size_t w) const { return points_[w]; }
    // Per welded vertex, the index of the seed nearest along the mesh, walking only through
    // allowed vertices; -1 where none reaches.
    std::vector<int> nearestSeed(const std::vector<std::size_t>& seeds,
                                 const std::vector<char>& allowed) const;

  private:
    std::vector<glm::dvec3> points_;
    std::vector<std::vector<std::size_t>> next_;
    std::vector<std::vector<std::size_t>> ids_;  // per primitive, per vertex
};

}  // namespace articula::character
