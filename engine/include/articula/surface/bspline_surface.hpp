#pragma once
// The head surface: a uniform B-spline surface, periodic in u and clamped in v (MODEL.md §1).
//
//   S(u, v) = sum_i sum_j P[i + nu*j] N_i(u) M_j(v)
//
// Parameter domain: u in [0, 1) around the head (wraps; control column i is centred at
// u = i/nu), v in [0, 1] bottom to top (v = 0 and v = 1 lie on the first and last rows'
// curves). Net layout: column i (around), row j (up), index i + nu*j, nu*nv points.
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <vector>

#include "articula/surface/bspline_basis.hpp"

namespace articula {

inline constexpr int kMaxNetSize = 256;

struct SurfaceSpec {
    int nu = 0;      // control columns (around, periodic)
    int nv = 0;      // control rows (bottom to top, clamped)
    int orderU = 4;  // 2..6
    int orderV = 4;  // 2..6
    bool operator==(const SurfaceSpec&) const = default;
};

// Empty when the spec is usable; otherwise why not, e.g.
// "order in u (5) is larger than the 4 control columns".
std::string checkSurfaceSpec(const SurfaceSpec& spec);

// Empty when net fits spec and is finite; otherwise the first problem found, naming the index.
std::string checkNet(const SurfaceSpec& spec, std::span<const glm::dvec3> net);

struct SurfacePoint {
    glm::dvec3 position{};
    glm::dvec3 du{}, dv{};           // first partial derivatives
    glm::dvec3 duu{}, duv{}, dvv{};  // second partial derivatives
};

class BSplineSurface {
  public:
    // Throws std::invalid_argument with the message of checkSurfaceSpec / checkNet.
    BSplineSurface(SurfaceSpec spec, std::vector<glm::dvec3> net);

    // Exact evaluation (double precision) at any finite (u, v); u wraps, v is clamped.
    SurfacePoint evaluate(double u, double v) const;
    // Unit normal (du x dv, pointing out of the head). At a degenerate point (du x dv = 0,
    // e.g. a row collapsed to a pole) the limit normal is used.
    glm::dvec3 normal(double u, double v) const;

    const SurfaceSpec& spec() const { return spec_; }
    const std::vector<glm::dvec3>& net() const { return net_; }
    const glm::dvec3& control(int i, int j) const { return net_[i + spec_.nu * j]; }

  private:
    SurfaceSpec spec_;
    std::vector<glm::dvec3> net_;
    PeriodicBasis basisU_;
    ClampedBasis basisV_;
};

// The limit normal where du x dv degenerates: near a collapsed row du ~ (v - v0) duv, so the
// normal is +-(duv x dv); side says which end (v < 0.5 bottom). Shared by the tessellator.
glm::dvec3 limitNormal(const glm::dvec3& du, const glm::dvec3& dv, const glm::dvec3& duv,
                       const glm::dvec3& duu, double v);

}  // namespace articula
