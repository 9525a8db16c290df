// Stacked boundaries spread under the cursor (boundary_fan.hpp).
#include "ui/boundary_fan.hpp"

#include <gtest/gtest.h>

namespace articula::editor {
namespace {

TEST(BoundaryFan, StackedBoundariesSpreadApartUnderTheCursor) {
    // Five at x = 100 (zero-length phonemes), one alone at 200.
    const std::vector<float> xs{100, 100, 100, 100, 100, 200};
    const BoundaryFan fan = spreadUnderCursor(xs, 6.0f, 2.0f, 101.0f);
    EXPECT_EQ(fan.first, 0);
    EXPECT_EQ(fan.last, 4);
    ASSERT_EQ(fan.xs.size(), 6u);
    EXPECT_FLOAT_EQ(fan.xs[0], 100.0f - 28.0f);  // 14 px apart, centred on 100
    EXPECT_FLOAT_EQ(fan.xs[2], 100.0f);
    EXPECT_FLOAT_EQ(fan.xs[4], 100.0f + 28.0f);
    EXPECT_FLOAT_EQ(fan.xs[5], 200.0f);
    // Each is 14 px from the next: more than a grab zone (12 px), so each can be grabbed.
    for (int k = 1; k < 5; ++k) EXPECT_GT(fan.xs[k] - fan.xs[k - 1], 12.0f);
    // The spread stays open over all of it, and closes beyond it.
    EXPECT_EQ(spreadUnderCursor(xs, 6.0f, 2.0f, 100.0f - 33.0f).first, 0);
    EXPECT_EQ(spreadUnderCursor(xs, 6.0f, 2.0f, 100.0f - 35.0f).first, -1);
    EXPECT_EQ(spreadUnderCursor(xs, 6.0f, 2.0f, 200.0f).first, -1);
    EXPECT_EQ(spreadUnderCursor(xs, 6.0f, 2.0f, std::nullopt).xs, xs);
}

TEST(BoundaryFan, BoundariesAGrabZoneApartStayWhereTheyAre) {
    const std::vector<float> xs{100, 112, 124};
    const BoundaryFan fan = spreadUnderCursor(xs, 6.0f, 2.0f, 112.0f);
    EXPECT_EQ(fan.first, -1);
    EXPECT_EQ(fan.xs, xs);
    // Two 5 px apart form a cluster.
    EXPECT_EQ(spreadUnderCursor({100, 105, 300}, 6.0f, 2.0f, 103.0f).last, 1);
}

}  // namespace
}  // namespace articula::editor
