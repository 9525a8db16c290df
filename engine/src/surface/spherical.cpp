#include "articula/surface/spherical.hpp"

#include <cmath>

namespace articula {

glm::dvec3 toCartesian(const Spherical& s) {
    const double c = std::cos(s.beta);
    return {s.r * c * std::sin(s.alpha), s.r * std::sin(s.beta), s.r * c * std::cos(s.alpha)};
}

Spherical toSpherical(const glm::dvec3& p) {
    const double horizontal = std::hypot(p.x, p.z);
    Spherical s;
    s.r = std::sqrt(horizontal * horizontal + p.y * p.y);
    s.alpha = horizontal > 0.0 ? std::atan2(p.x, p.z) : 0.0;
    s.beta = s.r > 0.0 ? std::atan2(p.y, horizontal) : 0.0;
    return s;
}

}  // namespace articula
