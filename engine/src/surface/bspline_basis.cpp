#include "articula/surface/bspline_basis.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace articula {
namespace {

void checkOrder(int n, int order, const char* what) {
    if (order < kMinOrder || order > kMaxOrder)
        throw std::invalid_argument(std::string(what) + ": order must be in 2..6, got " +
                                    std::to_string(order));
    if (n < order)
        throw std::invalid_argument(std::string(what) + ": " + std::to_string(n) +
                                    " controls are fewer than the order " + std::to_string(order));
}

// De Boor's triangular scheme with derivatives ("The NURBS Book", A2.3) for the functions
// span-p..span at t, knots given by an accessor. Fills value/d1/d2 (derivatives in t).
template <class Knot>
void basisWithDerivatives(int span, int order, double t, Knot knot, BasisSpan& out) {
    const int p = order - 1;
    double ndu[kMaxOrder][kMaxOrder];
    double left[kMaxOrder], right[kMaxOrder];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = t - knot(span + 1 - j);
        right[j] = knot(span + j) - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    for (int j = 0; j <= p; ++j) {
        out.value[j] = ndu[j][p];
        out.d1[j] = 0.0;
        out.d2[j] = 0.0;
    }
    const int maxDeriv = p < 2 ? p : 2;
    double a[2][kMaxOrder];
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= maxDeriv; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            (k == 1 ? out.d1 : out.d2)[r] = d;
            std::swap(s1, s2);
        }
    }
    // Scale by p!/(p-k)!.
    for (int j = 0; j <= p; ++j) {
        out.d1[j] *= p;
        out.d2[j] *= p * (p - 1);
    }
}

}  // namespace

PeriodicBasis::PeriodicBasis(int n, int order) : n_(n), order_(order) {
    checkOrder(n, order, "periodic basis");
}

BasisSpan PeriodicBasis::evaluate(double u) const {
    u -= std::floor(u);
    // In knot-index coordinates x_m = m: t = u*n + k/2.
    const double t = u * n_ + 0.5 * order_;
    int span = static_cast<int>(std::floor(t));
    BasisSpan out;
    out.order = order_;
    basisWithDerivatives(
        span, order_, t, [](int m) { return static_cast<double>(m); }, out);
    for (int j = 0; j < order_; ++j) {
        out.d1[j] *= n_;
        out.d2[j] *= static_cast<double>(n_) * n_;
    }
    out.first = ((span - (order_ - 1)) % n_ + n_) % n_;
    return out;
}

std::vector<double> clampedKnots(int n, int order) {
    std::vector<double> knots(n + order);
    const int interior = n - order;  // number of interior knots
    for (int m = 0; m < n + order; ++m) {
        if (m < order)
            knots[m] = 0.0;
        else if (m >= n)
            knots[m] = 1.0;
        else
            knots[m] = static_cast<double>(m - order + 1) / (interior + 1);
    }
    return knots;
}

ClampedBasis::ClampedBasis(int n, int order) : n_(n), order_(order) {
    checkOrder(n, order, "clamped basis");
    knots_ = clampedKnots(n, order);
}

BasisSpan ClampedBasis::evaluate(double v) const {
    v = v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
    // Span s in [order-1, n-1] with knots[s] <= v < knots[s+1]; uniform interior, so direct.
    const int spans = n_ - order_ + 1;
    int s = static_cast<int>(std::floor(v * spans));
    if (s >= spans) s = spans - 1;
    const int span = s + order_ - 1;
    BasisSpan out;
    out.order = order_;
    basisWithDerivatives(
        span, order_, v, [this](int m) { return knots_[m]; }, out);
    out.first = span - (order_ - 1);
    return out;
}

double ClampedBasis::greville(int j) const {
    double sum = 0.0;
    for (int m = j + 1; m < j + order_; ++m) sum += knots_[m];
    return sum / (order_ - 1);
}

double coxDeBoor(const std::vector<double>& knots, int i, int order, double t, int deriv) {
    if (order == 1) {
        if (deriv > 0) return 0.0;
        if (knots[i] <= t && t < knots[i + 1]) return 1.0;
        // Close the last non-empty interval so that t = last knot is inside the domain.
        const double last = knots.back();
        if (t == last && knots[i + 1] == last && knots[i] < last) return 1.0;
        return 0.0;
    }
    const double d1 = knots[i + order - 1] - knots[i];
    const double d2 = knots[i + order] - knots[i + 1];
    double result = 0.0;
    if (deriv == 0) {
        if (d1 != 0.0) result += (t - knots[i]) * coxDeBoor(knots, i, order - 1, t) / d1;
        if (d2 != 0.0)
            result += (knots[i + order] - t) * coxDeBoor(knots, i + 1, order - 1, t) / d2;
    } else {
        // N'_{i,k} = (k-1) [N_{i,k-1}/d1 - N_{i+1,k-1}/d2], applied recursively.
        if (d1 != 0.0) result += coxDeBoor(knots, i, order - 1, t, deriv - 1) / d1;
        if (d2 != 0.0) result -= coxDeBoor(knots, i + 1, order - 1, t, deriv - 1) / d2;
        result *= order - 1;
    }
    return result;
}

double coxDeBoorPeriodic(int n, int order, int i, double u, int deriv) {
    // Unrolled knots x_m = (m - k/2)/n for m in [-2k, n + 2k): enough to cover [0, 1).
    const int lo = -2 * order, hi = n + 2 * order;
    std::vector<double> knots;
    for (int m = lo; m <= hi + order; ++m) knots.push_back((m - 0.5 * order) / n);
    double sum = 0.0;
    for (int m = lo; m < hi; ++m) {
        if (((m % n) + n) % n != i) continue;
        sum += coxDeBoor(knots, m - lo, order, u, deriv);
    }
    return sum;
}

}  // namespace articula
