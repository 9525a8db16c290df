#include "articula/head/mouth_metrics.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "articula/surface/bspline_surface.hpp"

namespace articula {
namespace {

TEST(MouthMetrics, RestOfTheDefaultHeadHasClosedLipsAndAMouthWidth) {
    const HeadModel head = makeDefaultHead();
    const auto net = toCartesian(head.rest);
    const MouthMetrics m = measureMouth(head, net);
    EXPECT_LT(m.open, 0.03) << "lips nearly touch at rest";
    EXPECT_GT(m.width, 0.35);
    EXPECT_LT(m.width, 0.7);
    EXPECT_DOUBLE_EQ(m.protrusion, 0.0);
    // Against the exact evaluator.
    const BSplineSurface s(head.spec, net);
    auto at = [&](const char* n) {
        const Landmark* l = head.findLandmark(n);
        return s.evaluate(l->u, l->v).position;
    };
    EXPECT_NEAR(m.width,
                glm::distance(at(landmark::kMouthCornerLeft), at(landmark::kMouthCornerRight)),
                1e-12);
    EXPECT_NEAR(m.open, glm::distance(at(landmark::kUpperLipInner), at(landmark::kLowerLipInner)),
                1e-12);
}

TEST(MouthMetrics, MovingTheLipsForwardIsProtrusion) {
    const HeadModel head = makeDefaultHead();
    auto net = toCartesian(head.rest);
    for (auto& p : net) p.z += 0.1;  // the whole head moves forward: lips too
    EXPECT_NEAR(measureMouth(head, net).protrusion, 0.1, 1e-12);
}

TEST(MouthMetrics, RefusesAHeadWithoutLipLandmarks) {
    HeadModel head = makeDefaultHead();
    head.landmarks.clear();
    EXPECT_THROW(MouthMeter{head}, std::invalid_argument);
}

}  // namespace
}  // namespace articula
