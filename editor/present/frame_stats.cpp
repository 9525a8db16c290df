#include "present/frame_stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace articula {

double percentile(std::span<const double> samples, double p) {
    if (!(p > 0.0 && p <= 100.0))
        throw std::invalid_argument("percentile must be in (0, 100], got " + std::to_string(p));
    if (samples.empty()) return 0.0;
    std::vector<double> sorted(samples.begin(), samples.end());
    std::sort(sorted.begin(), sorted.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * double(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

FrameTimeSummary summarizeFrameTimes(std::span<const double> samples) {
    FrameTimeSummary s;
    s.count = samples.size();
    if (samples.empty()) return s;
    double sum = 0.0;
    for (double x : samples) sum += x;
    s.mean = sum / double(samples.size());
    s.p50 = percentile(samples, 50.0);
    s.p95 = percentile(samples, 95.0);
    s.max = *std::max_element(samples.begin(), samples.end());
    return s;
}

}  // namespace articula
