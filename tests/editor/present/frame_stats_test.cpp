// Nearest-rank percentiles of frame times (frame_stats.hpp).
#include "present/frame_stats.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace articula {
namespace {

TEST(FrameStats, NearestRankPercentiles) {
    std::vector<double> v;
    for (int k = 100; k >= 1; --k) v.push_back(k);  // unsorted input
    EXPECT_EQ(percentile(v, 50), 50);
    EXPECT_EQ(percentile(v, 95), 95);
    EXPECT_EQ(percentile(v, 100), 100);
    EXPECT_EQ(percentile(v, 0.5), 1);
    const std::vector<double> few = {3.0, 1.0, 2.0};
    EXPECT_EQ(percentile(few, 50), 2.0);  // rank ceil(1.5) = 2
    EXPECT_EQ(percentile(few, 95), 3.0);
    EXPECT_EQ(percentile(std::vector<double>{7.5}, 50), 7.5);
    EXPECT_EQ(percentile(std::vector<double>{}, 50), 0.0);
    EXPECT_THROW(percentile(v, 0), std::invalid_argument);
    EXPECT_THROW(percentile(v, 100.5), std::invalid_argument);
}

TEST(FrameStats, Summary) {
    const std::vector<double> v = {10, 12, 11, 30, 10, 10, 11, 12, 10, 14};
    const FrameTimeSummary s = summarizeFrameTimes(v);
    EXPECT_EQ(s.count, 10u);
    EXPECT_DOUBLE_EQ(s.mean, 13.0);
    EXPECT_EQ(s.p50, 11);
    EXPECT_EQ(s.p95, 30);
    EXPECT_EQ(s.max, 30);
    const FrameTimeSummary none = summarizeFrameTimes({});
    EXPECT_EQ(none.count, 0u);
    EXPECT_EQ(none.max, 0.0);
}

}  // namespace
}  // namespace articula
