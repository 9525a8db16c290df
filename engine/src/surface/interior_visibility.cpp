#include "articula/surface/interior_visibility.hpp"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <limits>

namespace articula {
namespace {

// True when the eye may look through the opening bounded by control row j.
bool openingVisible(const SurfaceSpec& spec, std::span<const glm::dvec3> net, int j,
                    const glm::dvec3& netCentre, double scale, const glm::dvec3& eye) {
    const int nu = spec.nu;
    const glm::dvec3* row = net.data() + std::size_t(nu) * j;
    glm::dvec3 centre(0.0);
    for (int i = 0; i < nu; ++i) centre += row[i];
    centre /= double(nu);
    // Newell's normal of the row polygon: robust for non-planar and ragged rows.
    glm::dvec3 normal(0.0);
    double extent = 0.0;
    for (int i = 0; i < nu; ++i) {
        const glm::dvec3& a = row[i];
        const glm::dvec3& b = row[(i + 1) % nu];
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                             (a.x - b.x) * (a.y + b.y));
        extent = std::max(extent, glm::length(a - centre));
    }
    const double tiny = 1e-9 * scale;
    if (extent <= tiny) return false;  // a pole: no opening
    const double area = glm::length(normal);
    if (area <= tiny * extent) return true;  // a degenerate (flat-folded) rim: assume open
    normal /= area;
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (int i = 0; i < nu; ++i) {
        const double d = glm::dot(row[i] - centre, normal);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    const double inside = glm::dot(netCentre - centre, normal);
    const double e = glm::dot(eye - centre, normal);
    const double margin = 1e-6 * scale;
    if (inside > 0) return !(e > hi + margin);
    if (inside < 0) return !(e < lo - margin);
    return true;
}

}  // namespace

bool interiorVisibleFrom(const SurfaceSpec& spec, std::span<const glm::dvec3> net,
                         const glm::dvec3& eye) {
    if (spec.nu < 3 || spec.nv < 2 || net.size() != std::size_t(spec.nu) * spec.nv) return true;
    glm::dvec3 lo = net.front(), hi = net.front(), centre(0.0);
    for (const auto& p : net) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        centre += p;
    }
    centre /= double(net.size());
    if (glm::all(glm::greaterThanEqual(eye, lo)) && glm::all(glm::lessThanEqual(eye, hi)))
        return true;
    const double scale = std::max(1e-300, glm::length(hi - lo));
    return openingVisible(spec, net, 0, centre, scale, eye) ||
           openingVisible(spec, net, spec.nv - 1, centre, scale, eye);
}

}  // namespace articula
