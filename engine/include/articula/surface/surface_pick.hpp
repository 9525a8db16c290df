#pragma once
// Picking on the head surface: which (u, v) a ray (a mouse click through the camera) hits,
// and where that is on the control grid (for placing a muscle centre by clicking the face).
//
// The ray is first intersected with the tessellated mesh (what the user sees), then the hit
// is refined on the exact surface by Newton's method, so the (u, v) does not depend on the
// display resolution beyond picking the right sheet of the surface.
#include <glm/vec3.hpp>
#include <optional>
#include <span>

#include "articula/surface/bspline_surface.hpp"
#include "articula/surface/tessellator.hpp"

namespace articula {

struct Ray {
    glm::dvec3 origin{};
    glm::dvec3 direction{0, 0, -1};  // need not be unit length; must not be zero
};

struct SurfaceHit {
    double u = 0.0;  // [0, 1)
    double v = 0.0;  // [0, 1]
    glm::dvec3 point{};
    double distance = 0.0;  // along the ray, in units of |direction|
};

// The nearest hit in front of the ray's origin, or nullopt when the ray misses the mesh.
// `vertices` is sampling.evaluate()'s output for the surface's net (6 floats a vertex,
// vertex a + su*b); the surface gives the exact refinement. Throws std::invalid_argument
// when vertices does not have sampling.vertexCount()*6 floats or the direction is zero.
// Cost: O(triangles) for the mesh pass, a few surface evaluations for the refinement.
std::optional<SurfaceHit> pickSurface(const BSplineSurface& surface, const Tessellator& sampling,
                                      std::span<const float> vertices, const Ray& ray);

// A fractional position on the control grid: column i in [0, nu), row j in [0, nv - 1].
struct GridPosition {
    double i = 0.0;
    double j = 0.0;
};

// The grid position whose control point "sits" at (u, v): i = u*nu (column i is centred at
// u = i/nu, wrapped into [0, nu)); j interpolates the rows' Greville abscissae in v linearly
// (row j sits at greville(j); v outside [greville(0), greville(nv-1)] = [0, 1] is clamped).
GridPosition gridPositionAt(const SurfaceSpec& spec, double u, double v);

// The inverse: the (u, v) where grid position (i, j) sits (i wrapped, j clamped to the
// grid). Returns {u, v}.
struct SurfaceParameter {
    double u = 0.0;
    double v = 0.0;
};
SurfaceParameter surfaceParameterAt(const SurfaceSpec& spec, double i, double j);

}  // namespace articula
