#include "articula/character/mesh_picking.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace articula::character {

std::optional<MeshHit> pickMesh(const CharacterMesh& mesh, const glm::dvec3& origin,
                                const glm::dvec3& direction, PickParts parts,
                                const std::vector<std::vector<glm::vec3>>* posed) {
    const double length = glm::length(direction);
    if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
    const glm::dvec3 d = direction / length;
    std::optional<MeshHit> best;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const CharacterPrimitive& p = mesh.primitives[pi];
        if (parts == PickParts::SkinOnly && p.role != PartRole::Skin) continue;
        const std::vector<glm::vec3>* positions = &p.positions;
        if (posed && pi < posed->size() && (*posed)[pi].size() == p.positions.size())
            positions = &(*posed)[pi];
        const std::size_t n = positions->size();
        for (std::size_t t = 0; t + 2 < p.triangles.size(); t += 3) {
            const std::uint32_t ia = p.triangles[t], ib = p.triangles[t + 1],
                                ic = p.triangles[t + 2];
            if (ia >= n || ib >= n || ic >= n) continue;
            // Moller-Trumbore, both sides.
            const glm::dvec3 a((*positions)[ia]), e1 = glm::dvec3((*positions)[ib]) - a,
                                                  e2 = glm::dvec3((*positions)[ic]) - a;
            const glm::dvec3 pv = glm::cross(d, e2);
            const double det = glm::dot(e1, pv);
            if (std::abs(det) < 1e-300) continue;
            const double inv = 1.0 / det;
            const glm::dvec3 tv = origin - a;
            const double bu = glm::dot(tv, pv) * inv;
            if (bu < 0.0 || bu > 1.0) continue;
            const glm::dvec3 qv = glm::cross(tv, e1);
            const double bv = glm::dot(d, qv) * inv;
            if (bv < 0.0 || bu + bv > 1.0) continue;
            const double dist = glm::dot(e2, qv) * inv;
            if (!(dist > 0.0) || (best && dist >= best->distance)) continue;
            best = MeshHit{
                int(pi), std::uint32_t(t / 3), {1.0 - bu - bv, bu, bv}, origin + dist * d, dist};
        }
    }
    return best;
}

std::optional<SurfacePoint> surfacePointOf(const Deformer& deformer, const CharacterMesh& mesh,
                                           const MeshHit& hit) {
    if (hit.primitive < 0 || std::size_t(hit.primitive) >= mesh.primitives.size())
        return std::nullopt;
    const CharacterPrimitive& p = mesh.primitives[hit.primitive];
    if (3 * std::size_t(hit.triangle) + 2 >= p.triangles.size()) return std::nullopt;
    double u[3], v[3];
    for (int k = 0; k < 3; ++k) {
        const auto* b = deformer.bindingOf(hit.primitive, p.triangles[3 * hit.triangle + k]);
        if (!b) return std::nullopt;
        u[k] = b->u;
        v[k] = b->v;
    }
    // u is periodic: the other two corners are taken to the side of the first nearest to it.
    for (int k = 1; k < 3; ++k) u[k] -= std::round(u[k] - u[0]);
    double uu = hit.barycentric.x * u[0] + hit.barycentric.y * u[1] + hit.barycentric.z * u[2];
    uu -= std::floor(uu);
    const double vv =
        hit.barycentric.x * v[0] + hit.barycentric.y * v[1] + hit.barycentric.z * v[2];
    return SurfacePoint{uu, std::clamp(vv, 0.0, 1.0)};
}

}  // namespace articula::character
