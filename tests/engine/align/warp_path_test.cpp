#include "articula/align/warp_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace articula {
namespace {

// A 1-D sequence from a function of time.
template <class F>
FeatureMatrix sequence(std::size_t n, F f) {
    FeatureMatrix m;
    m.frames = n;
    m.dimension = 1;
    for (std::size_t k = 0; k < n; ++k) m.values.push_back(static_cast<float>(f(k)));
    return m;
}

// The full, unconstrained DTW cost with the same step pattern (the reference).
double fullDtwCost(const FeatureMatrix& a, const FeatureMatrix& b) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> D(a.frames, std::vector<double>(b.frames, inf));
    for (std::size_t i = 0; i < a.frames; ++i)
        for (std::size_t j = 0; j < b.frames; ++j) {
            const double d = std::abs(a.values[i] - b.values[j]);
            if (i == 0 && j == 0)
                D[i][j] = 2 * d;
            else {
                double best = inf;
                if (i && j) best = std::min(best, D[i - 1][j - 1] + 2 * d);
                if (i) best = std::min(best, D[i - 1][j] + d);
                if (j) best = std::min(best, D[i][j - 1] + d);
                D[i][j] = best;
            }
        }
    return D.back().back();
}

double pathCost(const std::vector<WarpCell>& path) {
    double c = 2 * path[0].cost;
    for (std::size_t k = 1; k < path.size(); ++k) {
        const bool diagonal = path[k].a != path[k - 1].a && path[k].b != path[k - 1].b;
        c += (diagonal ? 2 : 1) * path[k].cost;
    }
    return c;
}

void expectValidPath(const std::vector<WarpCell>& path, std::size_t n, std::size_t m) {
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(path.front().a, 0u);
    EXPECT_EQ(path.front().b, 0u);
    EXPECT_EQ(path.back().a, n - 1);
    EXPECT_EQ(path.back().b, m - 1);
    for (std::size_t k = 1; k < path.size(); ++k) {
        const auto da = path[k].a - path[k - 1].a, db = path[k].b - path[k - 1].b;
        ASSERT_TRUE(da <= 1 && db <= 1 && da + db >= 1) << "step " << k;
    }
}

TEST(WarpPath, SmallSequencesMatchTheFullDtw) {
    const auto a = sequence(60, [](std::size_t k) { return std::sin(k * 0.2); });
    const auto b = sequence(90, [](std::size_t k) { return std::sin(k * 0.2 * 60 / 90); });
    const auto path = warpPath(a, b);
    expectValidPath(path, 60, 90);
    EXPECT_NEAR(pathCost(path), fullDtwCost(a, b), 1e-3);
}

TEST(WarpPath, RecoversAKnownWarpOnLongSequences) {
    // b(t) = a(w(t)) with w a smooth non-linear warp; the path must follow w.
    auto signal = [](double t) { return std::sin(t * 0.15) + 0.5 * std::sin(t * 0.037); };
    const std::size_t n = 3000, m = 4000;
    auto w = [&](double j) { return (n - 1) * std::pow(j / (m - 1), 1.3); };
    const auto a = sequence(n, [&](std::size_t k) { return signal(static_cast<double>(k)); });
    const auto b = sequence(m, [&](std::size_t k) { return signal(w(static_cast<double>(k))); });
    std::size_t cells = 0;
    WarpOptions unbounded;  // w's slope goes to 0 at the start, past any bound
    unbounded.maxRun = 0;
    const auto path = warpPath(a, b, unbounded, &cells);
    expectValidPath(path, n, m);
    double worst = 0;
    for (const WarpCell& c : path) worst = std::max(worst, std::abs(c.a - w(c.b)));
    EXPECT_LT(worst, 4.0);
    // Linear, not quadratic: far fewer cells than n * m.
    EXPECT_LT(cells, 120 * (n + m));
}

TEST(WarpPath, CellsGrowLinearly) {
    auto run = [](std::size_t n) {
        const auto a = sequence(n, [](std::size_t k) { return std::sin(k * 0.1); });
        const auto b = sequence(n + n / 3, [](std::size_t k) { return std::sin(k * 0.075); });
        std::size_t cells = 0;
        warpPath(a, b, {}, &cells);
        return static_cast<double>(cells);
    };
    const double small = run(2000), big = run(8000);
    EXPECT_LT(big / small, 4.6);  // 4x the length, ~4x the cells
}

// The rows (recording frames) the path pairs with columns [from, to) of b.
std::size_t rowsOf(const std::vector<WarpCell>& path, std::uint32_t from, std::uint32_t to) {
    std::uint32_t lo = UINT32_MAX, hi = 0;
    for (const WarpCell& c : path)
        if (c.b >= from && c.b < to) {
            lo = std::min(lo, c.a);
            hi = std::max(hi, c.a);
        }
    return hi >= lo ? hi - lo + 1 : 0;
}

TEST(WarpPath, ABoundedSlopeKeepsAWordTheRecordingSaysDifferently) {
    // The reference's word (10 frames of 5) is said unlike it in the recording (10 frames of
    // 1, nearer the 0 before it): unbounded, the warp stretches the 0 over them and collapses
    // the word onto a frame or two; bounded, the word keeps at least a third of its length.
    auto piecewise = [](float middle) {
        return sequence(70, [=](std::size_t k) { return k < 30 ? 0.0f : k < 40 ? middle : 6.0f; });
    };
    const auto recording = piecewise(1.0f), reference = piecewise(5.0f);
    WarpOptions unbounded;
    unbounded.maxRun = 0;
    EXPECT_LE(rowsOf(warpPath(recording, reference, unbounded), 30, 40), 2u);
    const auto bounded = warpPath(recording, reference);
    expectValidPath(bounded, 70, 70);
    EXPECT_GE(rowsOf(bounded, 30, 40), 4u);
    // Through quiet frames a run is free: a pause the reference lacks stands still on it.
    const auto pause = sequence(90, [](std::size_t k) {
        return k < 30 ? 1.0f : k < 70 ? 0.0f : 2.0f;
    });
    const auto noPause = sequence(40, [](std::size_t k) { return k < 30 ? 1.0f : 2.0f; });
    WarpQuiet quiet;
    for (std::size_t k = 0; k < 90; ++k) quiet.a.push_back(k >= 30 && k < 70);
    const auto held = warpPath(pause, noPause, {}, nullptr, &quiet);
    expectValidPath(held, 90, 40);
    for (const WarpCell& c : held) {
        if (c.a < 31 || c.a >= 69) continue;
        EXPECT_TRUE(c.b == 29 || c.b == 30) << c.a << " " << c.b;
    }
}

TEST(WarpPath, EveryPathIsConnectedWhateverTheBoundAndTheQuietFrames) {
    unsigned seed = 7;
    auto next = [&]() {
        seed = seed * 1103515245u + 12345u;
        return (seed >> 16) & 0x7fff;
    };
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t n = 1 + next() % 400, m = 1 + next() % 400;
        const auto a = sequence(n, [&](std::size_t) { return next() % 7; });
        const auto b = sequence(m, [&](std::size_t) { return next() % 7; });
        WarpQuiet quiet;
        if (trial % 2) {
            for (std::size_t k = 0; k < n; ++k) quiet.a.push_back(next() % 5 == 0);
            for (std::size_t k = 0; k < m; ++k) quiet.b.push_back(next() % 5 == 0);
        }
        WarpOptions o;
        o.maxRun = trial % 4;
        o.coarsestFrames = 20 + next() % 100;
        o.radius = 1 + next() % 8;
        const auto path = warpPath(a, b, o, nullptr, &quiet);
        expectValidPath(path, n, m);
        if (HasFatalFailure()) return;
    }
}

TEST(WarpPath, RefusesEmptyOrMismatched) {
    FeatureMatrix empty;
    empty.dimension = 1;
    const auto a = sequence(5, [](std::size_t k) { return k; });
    EXPECT_THROW(warpPath(a, empty), std::invalid_argument);
    FeatureMatrix two = a;
    two.dimension = 2;
    two.frames = 2;
    two.values.resize(4);
    EXPECT_THROW(warpPath(a, two), std::invalid_argument);
}

}  // namespace
}  // namespace articula
