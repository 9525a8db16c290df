#include "articula/surface/surface_pick.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <limits>
#include <stdexcept>
#include <string>

#include "ray_triangle.hpp"

namespace articula {
namespace {

double wrapUnit(double u) {
    u -= std::floor(u);
    return u >= 1.0 ? 0.0 : u;
}

}  // namespace

std::optional<SurfaceHit> pickSurface(const BSplineSurface& surface, const Tessellator& sampling,
                                      std::span<const float> vertices, const Ray& ray) {
    const int su = sampling.su(), sv = sampling.sv();
    if (vertices.size() != std::size_t(sampling.vertexCount()) * kFloatsPerVertex)
        throw std::invalid_argument("pickSurface: expected " +
                                    std::to_string(sampling.vertexCount() * kFloatsPerVertex) +
                                    " vertex floats, got " + std::to_string(vertices.size()));
    if (glm::dot(ray.direction, ray.direction) == 0.0)
        throw std::invalid_argument("pickSurface: the ray direction is zero");
    auto pos = [&](int a, int b) {
        const float* f = &vertices[(std::size_t(a % su) + std::size_t(su) * b) * kFloatsPerVertex];
        return glm::dvec3(f[0], f[1], f[2]);
    };
    double bestT = std::numeric_limits<double>::infinity();
    double bestU = 0.0, bestV = 0.0;
    for (int b = 0; b + 1 < sv; ++b)
        for (int a = 0; a < su; ++a) {
            // The quad's corners in parameter space (u unwrapped across the seam).
            const double u0 = double(a) / su, u1 = double(a + 1) / su;
            const double v0 = sampling.sampleV(b), v1 = sampling.sampleV(b + 1);
            const glm::dvec3 p00 = pos(a, b), p10 = pos(a + 1, b), p01 = pos(a, b + 1),
                             p11 = pos(a + 1, b + 1);
            double t, b1, b2;
            if (detail::intersectTriangle(ray.origin, ray.direction, p00, p10, p11, t, b1, b2) &&
                t < bestT) {
                bestT = t;
                bestU = u0 + b1 * (u1 - u0) + b2 * (u1 - u0);
                bestV = v0 + b2 * (v1 - v0);
            }
            if (detail::intersectTriangle(ray.origin, ray.direction, p00, p11, p01, t, b1, b2) &&
                t < bestT) {
                bestT = t;
                bestU = u0 + b1 * (u1 - u0);
                bestV = v0 + (b1 + b2) * (v1 - v0);
            }
        }
    if (!std::isfinite(bestT)) return std::nullopt;

    // Newton on S(u, v) - (o + t d) = 0 in the unknowns (u, v, t), from the mesh hit.
    SurfaceHit hit{wrapUnit(bestU), std::clamp(bestV, 0.0, 1.0), ray.origin + bestT * ray.direction,
                   bestT};
    double u = bestU, v = bestV, t = bestT;
    const double stepU = 1.0 / su, stepV = 1.0 / std::max(1, sv - 1);
    for (int iteration = 0; iteration < 8; ++iteration) {
        const SurfacePoint s = surface.evaluate(u, v);
        const glm::dvec3 f = s.position - (ray.origin + t * ray.direction);
        const glm::dmat3 jac(s.du, s.dv, -ray.direction);
        if (std::abs(glm::determinant(jac)) < 1e-18) break;
        const glm::dvec3 delta = glm::inverse(jac) * f;
        u -= delta.x;
        v -= delta.y;
        t -= delta.z;
        // A refinement that wanders off the picked quad's neighbourhood found another sheet.
        if (std::abs(u - bestU) > 2 * stepU || std::abs(v - bestV) > 2 * stepV || v < 0.0 ||
            v > 1.0 || !(t > 0.0))
            return hit;
        if (glm::length(f) < 1e-12) break;
    }
    const SurfacePoint s = surface.evaluate(u, v);
    const glm::dvec3 onRay = ray.origin + t * ray.direction;
    if (glm::length(s.position - onRay) > 1e-6 * (1.0 + glm::length(onRay))) return hit;
    return SurfaceHit{wrapUnit(u), v, s.position, t};
}

GridPosition gridPositionAt(const SurfaceSpec& spec, double u, double v) {
    const ClampedBasis basis(spec.nv, spec.orderV);
    double i = wrapUnit(u) * spec.nu;
    if (i >= spec.nu) i = 0.0;
    v = std::clamp(v, 0.0, 1.0);
    double j = spec.nv - 1;
    for (int row = 0; row + 1 < spec.nv; ++row) {
        const double g0 = basis.greville(row), g1 = basis.greville(row + 1);
        if (v <= g1) {
            j = row + (g1 > g0 ? (v - g0) / (g1 - g0) : 0.0);
            break;
        }
    }
    return {i, std::clamp(j, 0.0, double(spec.nv - 1))};
}

SurfaceParameter surfaceParameterAt(const SurfaceSpec& spec, double i, double j) {
    const ClampedBasis basis(spec.nv, spec.orderV);
    j = std::clamp(j, 0.0, double(spec.nv - 1));
    const int row = std::min(int(std::floor(j)), spec.nv - 2);
    const double f = j - row;
    const double v =
        row < 0 ? 0.0 : basis.greville(row) + f * (basis.greville(row + 1) - basis.greville(row));
    return {wrapUnit(i / spec.nu), std::clamp(v, 0.0, 1.0)};
}

}  // namespace articula
