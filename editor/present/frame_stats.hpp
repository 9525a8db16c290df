#pragma once
// Summaries of frame times (the editor's --bench and status bar): nearest-rank percentiles.
#include <cstddef>
#include <span>

namespace articula {

struct FrameTimeSummary {
    std::size_t count = 0;
    double mean = 0.0;
    double p50 = 0.0;
    double p95 = 0.0;
    double max = 0.0;
};

// Nearest-rank percentile p in (0, 100] of the samples: the smallest value such that at
// least p% of the samples are <= it. 0 for no samples. Throws std::invalid_argument for p
// outside (0, 100].
double percentile(std::span<const double> samples, double p);

// count, mean, p50, p95 and max of the samples (all 0 for none). Units are the caller's.
FrameTimeSummary summarizeFrameTimes(std::span<const double> samples);

}  // namespace articula
