#pragma once
// Ray against triangle (Moller-Trumbore), shared by picking and occlusion. Internal header.
#include <cmath>
#include <glm/geometric.hpp>

namespace articula::detail {

// The ray o + t d meets triangle (p0, p1, p2) at t > 0: t and the barycentric (b1, b2) of
// the hit (weights of p1 and p2). Rays parallel to the plane miss.
inline bool intersectTriangle(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& p0,
                              const glm::dvec3& p1, const glm::dvec3& p2, double& t, double& b1,
                              double& b2) {
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-18) return false;
    const double inv = 1.0 / det;
    const glm::dvec3 s = o - p0;
    b1 = glm::dot(s, p) * inv;
    if (b1 < 0.0 || b1 > 1.0) return false;
    const glm::dvec3 q = glm::cross(s, e1);
    b2 = glm::dot(d, q) * inv;
    if (b2 < 0.0 || b1 + b2 > 1.0) return false;
    t = glm::dot(e2, q) * inv;
    return t > 0.0;
}

}  // namespace articula::detail
