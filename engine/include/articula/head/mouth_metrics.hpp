#pragma once
// Measurements of the mouth on a (deformed) control net, from the head's lip landmarks:
//   open        distance between the lips' contact edges at the midline (upper_lip_inner to
//               lower_lip_inner), head units; small when the lips touch
//   width       distance between the mouth corners (mouth_corner_left to _right)
//   protrusion  forward (+z) movement of the lips' outer middles (upper_lip, lower_lip),
//               averaged, relative to the rest net; > 0 when the lips push out
// The head must carry those six landmarks (library validation guarantees it).
#include <array>
#include <glm/vec3.hpp>
#include <span>

#include "articula/head/head_model.hpp"
#include "articula/surface/bspline_basis.hpp"

namespace articula {

struct MouthMetrics {
    double open = 0.0;
    double width = 0.0;
    double protrusion = 0.0;
};

class MouthMeter {
  public:
    // Throws std::invalid_argument naming a missing landmark.
    explicit MouthMeter(const HeadModel& head);
    // net: nu*nv points, index i + nu*j (the deformed head in x, y, z).
    MouthMetrics measure(std::span<const glm::dvec3> net) const;
    const MouthMetrics& rest() const { return rest_; }

  private:
    struct Probe {
        BasisSpan u, v;
    };
    glm::dvec3 point(const Probe& p, std::span<const glm::dvec3> net) const;
    MouthMetrics measureRaw(std::span<const glm::dvec3> net) const;

    SurfaceSpec spec_;
    std::array<Probe, 6> probes_;  // upper inner, lower inner, left, right, upper, lower
    double restLipZ_ = 0.0;
    MouthMetrics rest_;
};

// One-off convenience (builds a MouthMeter).
MouthMetrics measureMouth(const HeadModel& head, std::span<const glm::dvec3> net);

}  // namespace articula
