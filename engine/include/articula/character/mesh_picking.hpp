#pragma once
// Picking on the character's own mesh (the editor places muscles there): the nearest triangle a
// view ray hits, and where that hit sits on the fitted head surface, (u, v), through the bind
// (deformer.hpp): the barycentric mix of its three vertices' bindings.
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "articula/character/character_mesh.hpp"
#include "articula/character/deformer.hpp"

namespace articula::character {

struct MeshHit {
    int primitive = -1;           // index into mesh.primitives
    std::uint32_t triangle = 0;   // index of the triangle (its vertices at 3 * triangle ...)
    glm::dvec3 barycentric{0.0};  // weights of the triangle's three vertices (sum 1)
    glm::dvec3 point{0.0};        // the hit, in the fit space
    double distance = 0.0;        // along the (unit) ray
};

// Which primitives a ray can hit: every one, or the skin only (eyes' shells and hair do not hide
// the face from a muscle being placed).
enum class PickParts { All, SkinOnly };

// The nearest hit of the ray origin + t * direction (t > 0; direction need not be unit) with
// the mesh's triangles (both sides). `posed`, when not null, gives per primitive the positions
// drawn (empty entries: the rest positions). nullopt when nothing is hit. Brute force over the
// triangles: about a millisecond per 50k triangles, for a click, not per pixel.
std::optional<MeshHit> pickMesh(const CharacterMesh& mesh, const glm::dvec3& origin,
                                const glm::dvec3& direction, PickParts parts = PickParts::All,
                                const std::vector<std::vector<glm::vec3>>* posed = nullptr);

// Where the head surface is under a hit: u in [0, 1) (periodic: the seam is crossed the short
// way), v in [0, 1]. nullopt when one of the triangle's vertices is not bound (outside the
// face's falloff, or not skin): a muscle there would not move this mesh.
struct SurfacePoint {
    double u = 0.0, v = 0.0;
};
std::optional<SurfacePoint> surfacePointOf(const Deformer& deformer, const CharacterMesh& mesh,
                                           const MeshHit& hit);

}  // namespace articula::character
