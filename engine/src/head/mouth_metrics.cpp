#include "articula/head/mouth_metrics.hpp"

#include <glm/geometric.hpp>
#include <stdexcept>
#include <string>

namespace articula {

MouthMeter::MouthMeter(const HeadModel& head) : spec_(head.spec) {
    const PeriodicBasis bu(spec_.nu, spec_.orderU);
    const ClampedBasis bv(spec_.nv, spec_.orderV);
    const char* names[6] = {landmark::kUpperLipInner,   landmark::kLowerLipInner,
                            landmark::kMouthCornerLeft, landmark::kMouthCornerRight,
                            landmark::kUpperLip,        landmark::kLowerLip};
    for (int k = 0; k < 6; ++k) {
        const Landmark* l = head.findLandmark(names[k]);
        if (!l)
            throw std::invalid_argument(std::string("the head has no landmark '") + names[k] +
                                        "' to measure the mouth with");
        probes_[k] = {bu.evaluate(l->u), bv.evaluate(l->v)};
    }
    const auto restNet = toCartesian(head.rest);
    rest_ = measureRaw(restNet);
    restLipZ_ = rest_.protrusion;
    rest_.protrusion = 0.0;
}

glm::dvec3 MouthMeter::point(const Probe& p, std::span<const glm::dvec3> net) const {
    glm::dvec3 sum{0.0};
    for (int l = 0; l < p.v.order; ++l)
        for (int k = 0; k < p.u.order; ++k) {
            const int i = (p.u.first + k) % spec_.nu, j = p.v.first + l;
            sum += (p.u.value[k] * p.v.value[l]) * net[i + spec_.nu * j];
        }
    return sum;
}

MouthMetrics MouthMeter::measureRaw(std::span<const glm::dvec3> net) const {
    if (net.size() != static_cast<std::size_t>(spec_.nu) * spec_.nv)
        throw std::invalid_argument("mouth metrics: the net has " + std::to_string(net.size()) +
                                    " points, expected " + std::to_string(spec_.nu * spec_.nv));
    glm::dvec3 p[6];
    for (int k = 0; k < 6; ++k) p[k] = point(probes_[k], net);
    return {glm::distance(p[0], p[1]), glm::distance(p[2], p[3]), 0.5 * (p[4].z + p[5].z)};
}

MouthMetrics MouthMeter::measure(std::span<const glm::dvec3> net) const {
    MouthMetrics m = measureRaw(net);
    m.protrusion -= restLipZ_;
    return m;
}

MouthMetrics measureMouth(const HeadModel& head, std::span<const glm::dvec3> net) {
    return MouthMeter(head).measure(net);
}

}  // namespace articula
