#pragma once
// Uniform B-spline basis functions (MODEL.md §1).
//
// Orders 2..6 ("order" k = degree + 1). Two kinds of knot vector:
//  * periodic (closed, used in u): n basis functions, knots x_m = (m - k/2) / n for every
//    integer m, so basis i is centred at u = i/n and indices wrap modulo n; u in [0, 1).
//  * clamped (open uniform, used in v): n basis functions, k knots at 0, n - k uniform
//    interior knots, k knots at 1; v in [0, 1]; the curve interpolates the end controls.
//
// Two evaluators:
//  * coxDeBoor*: the plain textbook recursion over the whole knot vector (Rogers), slow,
//    kept as the reference the fast path is tested against.
//  * PeriodicBasis / ClampedBasis::evaluate: only the k non-zero functions of the span,
//    with first and second derivatives (de Boor's triangular scheme, "The NURBS Book" A2.3).
#include <array>
#include <vector>

namespace articula {

inline constexpr int kMinOrder = 2;
inline constexpr int kMaxOrder = 6;

// Non-zero basis functions at one parameter: function `first + k` (wrapped modulo n for
// periodic bases) has value value[k], derivative d1[k] and second derivative d2[k] with
// respect to the parameter (u or v in [0, 1]), for k in [0, order).
struct BasisSpan {
    int first = 0;
    int order = 0;
    std::array<double, kMaxOrder> value{};
    std::array<double, kMaxOrder> d1{};
    std::array<double, kMaxOrder> d2{};
};

class PeriodicBasis {
  public:
    // Throws std::invalid_argument unless 2 <= order <= 6 and n >= order.
    PeriodicBasis(int n, int order);
    // u is reduced modulo 1 first, so any finite u is accepted.
    BasisSpan evaluate(double u) const;
    int count() const { return n_; }
    int order() const { return order_; }

  private:
    int n_;
    int order_;
};

class ClampedBasis {
  public:
    // Throws std::invalid_argument unless 2 <= order <= 6 and n >= order.
    ClampedBasis(int n, int order);
    // v is clamped to [0, 1]; v = 1 belongs to the last span.
    BasisSpan evaluate(double v) const;
    // The Greville abscissa of control j: where control j "sits" in parameter space.
    double greville(int j) const;
    const std::vector<double>& knots() const { return knots_; }
    int count() const { return n_; }
    int order() const { return order_; }

  private:
    int n_;
    int order_;
    std::vector<double> knots_;
};

// ---- Reference evaluators (textbook recursion, whole knot vector) ----

// Clamped knot vector of n controls and the given order: n + order knots in [0, 1].
std::vector<double> clampedKnots(int n, int order);

// N_{i,k}(t) by the recursion with 0/0 = 0; derivative `deriv` in 0..2. For t equal to the
// last knot, the last non-empty interval is taken as closed so the curve reaches its end.
double coxDeBoor(const std::vector<double>& knots, int i, int order, double t, int deriv = 0);

// Periodic basis function i (0 <= i < n) at u in [0, 1), as the sum of the textbook
// functions over the unrolled knot vector x_m = (m - k/2)/n of every index m = i (mod n).
double coxDeBoorPeriodic(int n, int order, int i, double u, int deriv = 0);

}  // namespace articula
