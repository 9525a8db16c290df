#pragma once
// Control points live in spherical coordinates about the head centre (MODEL.md §2):
//   x = r cos(beta) sin(alpha),  y = r sin(beta),  z = r cos(beta) cos(alpha)
// y is up, alpha = 0 looks out of the face (+z) and grows towards +x (the head's own left),
// beta is latitude in [-pi/2, pi/2].
#include <glm/vec3.hpp>

namespace articula {

struct Spherical {
    double alpha = 0.0;  // longitude, radians
    double beta = 0.0;   // latitude, radians
    double r = 0.0;      // distance from the head centre
};

glm::dvec3 toCartesian(const Spherical& s);

// Inverse of toCartesian: alpha in (-pi, pi], beta in [-pi/2, pi/2], r >= 0.
// At the poles (x = z = 0) alpha is 0; at the origin everything is 0.
Spherical toSpherical(const glm::dvec3& p);

}  // namespace articula
