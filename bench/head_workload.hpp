#pragma once
// The canonical tessellation workloads of BENCH.md (head40x30, head80x60): a bicubic
// uniform B-spline surface, periodic in u and clamped in v, with a head-like control net,
// sampled on a regular su x sv grid (u = a/su, the seam once; v = b/(sv-1), both ends).
#include <cmath>
#include <glm/vec3.hpp>
#include <numbers>
#include <vector>

#include "articula/surface/bspline_surface.hpp"

namespace articula::bench {

struct HeadWorkload {
    int nu, nv;  // control net
    int su, sv;  // samples
    int samples() const { return su * sv; }
    SurfaceSpec spec() const { return {nu, nv, 4, 4}; }
};

inline constexpr HeadWorkload kHead40x30{40, 30, 320, 240};
inline constexpr HeadWorkload kHead80x60{80, 60, 640, 480};

// BENCH.md's net: column i (wraps), row j, index i + nu*j.
inline std::vector<glm::dvec3> headNet(const HeadWorkload& w) {
    const double pi = std::numbers::pi;
    std::vector<glm::dvec3> net(static_cast<std::size_t>(w.nu) * w.nv);
    for (int j = 0; j < w.nv; ++j)
        for (int i = 0; i < w.nu; ++i) {
            const double alpha = 2 * pi * i / w.nu;
            const double beta = -pi / 2 * 0.95 + 0.95 * pi * j / (w.nv - 1);
            const double r = 1 + 0.05 * std::sin(3 * alpha) * std::cos(2 * beta);
            net[i + w.nu * j] = {r * std::cos(beta) * std::sin(alpha), r * std::sin(beta),
                                 r * std::cos(beta) * std::cos(alpha)};
        }
    return net;
}

}  // namespace articula::bench
