// The fast span evaluator against the textbook Cox-de Boor recursion, and the basis
// properties every B-spline basis must have.
#include "articula/surface/bspline_basis.hpp"

#include <gtest/gtest.h>

#include <random>

namespace articula {
namespace {

TEST(BSplineBasis, PeriodicMatchesTextbookRecursion) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> param(0.0, 1.0);
    for (int order = 2; order <= 6; ++order)
        for (int n : {order, order + 1, 9, 40}) {
            const PeriodicBasis basis(n, order);
            for (int trial = 0; trial < 25; ++trial) {
                const double u = trial == 0 ? 0.0 : param(rng);
                const BasisSpan s = basis.evaluate(u);
                std::vector<double> fast(n, 0.0), fastD1(n, 0.0), fastD2(n, 0.0);
                for (int k = 0; k < order; ++k) {
                    fast[(s.first + k) % n] += s.value[k];
                    fastD1[(s.first + k) % n] += s.d1[k];
                    fastD2[(s.first + k) % n] += s.d2[k];
                }
                for (int i = 0; i < n; ++i) {
                    EXPECT_NEAR(fast[i], coxDeBoorPeriodic(n, order, i, u), 1e-12)
                        << "order " << order << " n " << n << " u " << u << " i " << i;
                    EXPECT_NEAR(fastD1[i], coxDeBoorPeriodic(n, order, i, u, 1), 1e-9 * n);
                    if (order >= 3) {
                        EXPECT_NEAR(fastD2[i], coxDeBoorPeriodic(n, order, i, u, 2), 1e-7 * n * n);
                    }
                }
            }
        }
}

TEST(BSplineBasis, ClampedMatchesTextbookRecursion) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> param(0.0, 1.0);
    for (int order = 2; order <= 6; ++order)
        for (int n : {order, order + 1, 10, 30}) {
            const ClampedBasis basis(n, order);
            const auto knots = clampedKnots(n, order);
            for (int trial = 0; trial < 25; ++trial) {
                const double v = trial == 0 ? 0.0 : trial == 1 ? 1.0 : param(rng);
                const BasisSpan s = basis.evaluate(v);
                std::vector<double> fast(n, 0.0), fastD1(n, 0.0);
                for (int k = 0; k < order; ++k) {
                    fast[s.first + k] = s.value[k];
                    fastD1[s.first + k] = s.d1[k];
                }
                for (int i = 0; i < n; ++i) {
                    EXPECT_NEAR(fast[i], coxDeBoor(knots, i, order, v), 1e-12)
                        << "order " << order << " n " << n << " v " << v << " i " << i;
                    EXPECT_NEAR(fastD1[i], coxDeBoor(knots, i, order, v, 1), 1e-9 * n);
                }
            }
        }
}

TEST(BSplineBasis, PartitionOfUnityNonNegativityAndSupport) {
    for (int order = 2; order <= 6; ++order) {
        const int n = 12;
        const PeriodicBasis pb(n, order);
        const ClampedBasis cb(n, order);
        for (int step = 0; step <= 400; ++step) {
            const double t = step / 400.0;
            for (const BasisSpan& s : {pb.evaluate(t), cb.evaluate(t)}) {
                double sum = 0.0, d1 = 0.0;
                for (int k = 0; k < order; ++k) {
                    EXPECT_GE(s.value[k], -1e-15);
                    sum += s.value[k];
                    d1 += s.d1[k];
                }
                EXPECT_NEAR(sum, 1.0, 1e-13);
                EXPECT_NEAR(d1, 0.0, 1e-9);
            }
            // Support: periodic function i is zero farther than order/2 knot spans from i/n.
            for (int i = 0; i < n; ++i) {
                double d = std::abs(t - double(i) / n);
                d = std::min(d, 1.0 - d);
                if (d >= 0.5 * order / n + 1e-12) {
                    EXPECT_EQ(coxDeBoorPeriodic(n, order, i, t), 0.0) << i << " at " << t;
                }
            }
        }
    }
}

TEST(BSplineBasis, PeriodicFunctionIsCentredOnItsColumn) {
    for (int order = 2; order <= 6; ++order) {
        const int n = 10;
        for (int i = 0; i < n; ++i) {
            const double c = double(i) / n, h = 0.37 / n;
            const double left = coxDeBoorPeriodic(n, order, i, std::fmod(c - h + 1.0, 1.0));
            const double right = coxDeBoorPeriodic(n, order, i, std::fmod(c + h, 1.0));
            EXPECT_NEAR(left, right, 1e-12) << "order " << order << " column " << i;
        }
    }
}

TEST(BSplineBasis, RefusesBadOrders) {
    EXPECT_THROW(PeriodicBasis(5, 1), std::invalid_argument);
    EXPECT_THROW(PeriodicBasis(5, 7), std::invalid_argument);
    EXPECT_THROW(ClampedBasis(3, 4), std::invalid_argument);
    try {
        ClampedBasis(3, 4);
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "clamped basis: 3 controls are fewer than the order 4");
    }
}

TEST(BSplineBasis, GrevilleOfClampedEndsAreTheEnds) {
    const ClampedBasis b(30, 4);
    EXPECT_DOUBLE_EQ(b.greville(0), 0.0);
    EXPECT_DOUBLE_EQ(b.greville(29), 1.0);
    for (int j = 1; j < 30; ++j) EXPECT_GT(b.greville(j), b.greville(j - 1));
}

}  // namespace
}  // namespace articula
