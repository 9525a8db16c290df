#include "articula/surface/bspline_surface.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

namespace articula {

std::string checkSurfaceSpec(const SurfaceSpec& s) {
    auto n = [](int x) { return std::to_string(x); };
    if (s.nu <= 0 || s.nv <= 0) return "the control net is empty (" + n(s.nu) + "x" + n(s.nv) + ")";
    if (s.nu > kMaxNetSize || s.nv > kMaxNetSize)
        return "the control net " + n(s.nu) + "x" + n(s.nv) + " is larger than " + n(kMaxNetSize) +
               "x" + n(kMaxNetSize);
    if (s.orderU < kMinOrder || s.orderU > kMaxOrder)
        return "order in u must be in 2..6, got " + n(s.orderU);
    if (s.orderV < kMinOrder || s.orderV > kMaxOrder)
        return "order in v must be in 2..6, got " + n(s.orderV);
    if (s.orderU > s.nu)
        return "order in u (" + n(s.orderU) + ") is larger than the " + n(s.nu) +
               " control columns";
    if (s.orderV > s.nv)
        return "order in v (" + n(s.orderV) + ") is larger than the " + n(s.nv) + " control rows";
    return {};
}

std::string checkNet(const SurfaceSpec& spec, std::span<const glm::dvec3> net) {
    if (auto e = checkSurfaceSpec(spec); !e.empty()) return e;
    const std::size_t want = static_cast<std::size_t>(spec.nu) * spec.nv;
    if (net.size() != want)
        return "the control net has " + std::to_string(net.size()) + " points, expected " +
               std::to_string(want) + " (" + std::to_string(spec.nu) + "x" +
               std::to_string(spec.nv) + ")";
    for (std::size_t k = 0; k < net.size(); ++k) {
        const auto& p = net[k];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return "control point (i=" + std::to_string(k % spec.nu) +
                   ", j=" + std::to_string(k / spec.nu) + ") is not finite";
    }
    return {};
}

namespace {
const SurfaceSpec& checked(const SurfaceSpec& spec, const std::vector<glm::dvec3>& net) {
    if (auto e = checkNet(spec, net); !e.empty()) throw std::invalid_argument(e);
    return spec;
}
}  // namespace

BSplineSurface::BSplineSurface(SurfaceSpec spec, std::vector<glm::dvec3> net)
    : spec_(checked(spec, net)),
      net_(std::move(net)),
      basisU_(spec.nu, spec.orderU),
      basisV_(spec.nv, spec.orderV) {}

SurfacePoint BSplineSurface::evaluate(double u, double v) const {
    const BasisSpan bu = basisU_.evaluate(u);
    const BasisSpan bv = basisV_.evaluate(v);
    SurfacePoint p;
    for (int l = 0; l < bv.order; ++l) {
        const int j = bv.first + l;
        for (int k = 0; k < bu.order; ++k) {
            const int i = (bu.first + k) % spec_.nu;
            const glm::dvec3& c = net_[i + spec_.nu * j];
            p.position += (bu.value[k] * bv.value[l]) * c;
            p.du += (bu.d1[k] * bv.value[l]) * c;
            p.dv += (bu.value[k] * bv.d1[l]) * c;
            p.duu += (bu.d2[k] * bv.value[l]) * c;
            p.duv += (bu.d1[k] * bv.d1[l]) * c;
            p.dvv += (bu.value[k] * bv.d2[l]) * c;
        }
    }
    return p;
}

glm::dvec3 limitNormal(const glm::dvec3& du, const glm::dvec3& dv, const glm::dvec3& duv,
                       const glm::dvec3& duu, double v) {
    glm::dvec3 n = glm::cross(du, dv);
    // Degenerate when |du x dv| is rounding noise against |dv|^2 (du has collapsed).
    const double dv2 = glm::dot(dv, dv);
    if (glm::dot(n, n) > 1e-20 * dv2 * dv2 && glm::dot(n, n) > 1e-300) return glm::normalize(n);
    // Collapsed row: du -> 0 like (v - v0) * duv; the sign of (v - v0) flips at the top.
    const double side = v < 0.5 ? 1.0 : -1.0;
    n = side * glm::cross(duv, dv);
    if (glm::dot(n, n) > 1e-24) return glm::normalize(n);
    n = glm::cross(duu, dv);  // both tangent and its v-derivative vanish: next order term
    if (glm::dot(n, n) > 1e-24) return glm::normalize(side * n);
    return {0.0, v < 0.5 ? -1.0 : 1.0, 0.0};
}

glm::dvec3 BSplineSurface::normal(double u, double v) const {
    const SurfacePoint p = evaluate(u, v);
    return limitNormal(p.du, p.dv, p.duv, p.duu, v);
}

}  // namespace articula
