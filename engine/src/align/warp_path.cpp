#include "articula/align/warp_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace articula {
namespace {

// Per row i of a, the columns [lo[i], hi[i]] of b the DP may visit.
struct Window {
    std::vector<std::uint32_t> lo, hi;
};

float distance(const FeatureMatrix& a, std::size_t i, const FeatureMatrix& b, std::size_t j) {
    const float* x = a.row(i);
    const float* y = b.row(j);
    float sum = 0.0f;
    for (std::size_t d = 0; d < a.dimension; ++d) {
        const float t = x[d] - y[d];
        sum += t * t;
    }
    return std::sqrt(sum);
}

FeatureMatrix halved(const FeatureMatrix& m) {
    FeatureMatrix h;
    h.frames = (m.frames + 1) / 2;
    h.dimension = m.dimension;
    h.values.resize(h.frames * h.dimension);
    for (std::size_t k = 0; k < h.frames; ++k) {
        const std::size_t first = 2 * k, second = std::min(2 * k + 1, m.frames - 1);
        for (std::size_t d = 0; d < m.dimension; ++d)
            h.values[k * h.dimension + d] = 0.5f * (m.row(first)[d] + m.row(second)[d]);
    }
    return h;
}

// Per frame of a level, whether a straight run through it is free (WarpQuiet); empty: none.
struct Quiet {
    std::vector<bool> a, b;
    bool inA(std::size_t i) const { return !a.empty() && a[i]; }
    bool inB(std::size_t j) const { return !b.empty() && b[j]; }
};

std::vector<bool> halvedMask(const std::vector<bool>& m) {
    if (m.empty()) return {};
    std::vector<bool> h((m.size() + 1) / 2);
    for (std::size_t k = 0; k < h.size(); ++k)
        h[k] = m[2 * k] || m[std::min(2 * k + 1, m.size() - 1)];
    return h;
}

// The move into a cell: the diagonal, a diagonal followed by r steps along a (-r) or along
// b (kDiagonal + r), or one free straight step (kFreeA, kFreeB).
constexpr int kStart = 0, kDiagonal = 1, kFreeA = 100, kFreeB = 101;

// The DTW inside `w`; with maxRun > 0 every straight run outside the quiet frames is at most
// maxRun steps after a diagonal. Empty when no such path reaches the corner.
std::vector<WarpCell> dtwInWindow(const FeatureMatrix& a, const FeatureMatrix& b, const Window& w,
                                  const Quiet& quiet, std::size_t maxRun, std::size_t* visited) {
    const std::size_t n = a.frames;
    const bool bounded = maxRun > 0;
    const long long run = bounded ? static_cast<long long>(maxRun) : 0;
    std::vector<std::size_t> offset(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + (w.hi[i] - w.lo[i] + 1);
    if (visited) *visited += offset[n];
    constexpr float inf = std::numeric_limits<float>::infinity();
    std::vector<float> total(offset[n], inf), local(offset[n]);
    std::vector<int> move(offset[n], kStart);
    auto inside = [&](long long i, long long j) {
        return i >= 0 && j >= 0 && i < static_cast<long long>(n) && j >= w.lo[i] && j <= w.hi[i];
    };
    auto cell = [&](long long i, long long j) {
        return offset[static_cast<std::size_t>(i)] + static_cast<std::size_t>(j - w.lo[i]);
    };
    auto at = [&](long long i, long long j) -> float {
        return inside(i, j) ? total[cell(i, j)] : inf;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const auto ii = static_cast<long long>(i);
        for (std::size_t j = w.lo[i]; j <= w.hi[i]; ++j) {
            const auto jj = static_cast<long long>(j);
            const float d = distance(a, i, b, j);
            local[cell(ii, jj)] = d;
            float best = inf;
            int how = kStart;
            auto consider = [&](float value, int code) {
                if (value < best) {
                    best = value;
                    how = code;
                }
            };
            if (i == 0 && j == 0) {
                best = 2.0f * d;
            } else {
                consider(at(ii - 1, jj - 1) + 2.0f * d, kDiagonal);
                // A free straight step: unbounded, through quiet frames or at the edges
                // (the first row or column has no diagonal to restart a run).
                const bool edgeA = jj == 0 && (!bounded || ii <= run);
                const bool edgeB = ii == 0 && (!bounded || jj <= run);
                if (!bounded || quiet.inA(i) || edgeA) consider(at(ii - 1, jj) + d, kFreeA);
                if (!bounded || quiet.inB(j) || edgeB) consider(at(ii, jj - 1) + d, kFreeB);
                if (bounded) {
                    // A diagonal into (i, j - r), then r steps along b in row i.
                    float along = d;
                    for (long long r = 1; r <= run && inside(ii, jj - r); ++r) {
                        consider(at(ii - 1, jj - r - 1) + 2.0f * local[cell(ii, jj - r)] + along,
                                 kDiagonal + static_cast<int>(r));
                        along += local[cell(ii, jj - r)];
                    }
                    // A diagonal into (i - r, j), then r steps along a in column j.
                    along = d;
                    for (long long r = 1; r <= run && inside(ii - r, jj); ++r) {
                        consider(at(ii - r - 1, jj - 1) + 2.0f * local[cell(ii - r, jj)] + along,
                                 -static_cast<int>(r));
                        along += local[cell(ii - r, jj)];
                    }
                }
            }
            total[cell(ii, jj)] = best;
            move[cell(ii, jj)] = how;
        }
    }
    long long i = static_cast<long long>(n) - 1, j = static_cast<long long>(b.frames) - 1;
    if (!inside(i, j) || !(total[cell(i, j)] < inf)) return {};
    std::vector<WarpCell> path;
    auto push = [&](long long x, long long y) {
        path.push_back(
            {static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), local[cell(x, y)]});
    };
    push(i, j);
    while (i > 0 || j > 0) {
        const int how = move[cell(i, j)];
        if (how == kFreeA) {
            --i;
        } else if (how == kFreeB) {
            --j;
        } else if (how == kDiagonal) {
            --i;
            --j;
        } else if (how > kDiagonal) {  // r steps along b, then the diagonal
            for (int r = 0; r < how - kDiagonal; ++r) push(i, --j);
            --i;
            --j;
        } else if (how < 0) {
            for (int r = 0; r < -how; ++r) push(--i, j);
            --i;
            --j;
        } else {
            break;  // kStart only at (0, 0)
        }
        push(i, j);
    }
    std::reverse(path.begin(), path.end());
    return path;
}

std::vector<WarpCell> multiResolution(const FeatureMatrix& a, const FeatureMatrix& b,
                                      const Quiet& quiet, const WarpOptions& o,
                                      std::size_t* visited) {
    const std::size_t n = a.frames, m = b.frames;
    Window w;
    w.lo.assign(n, 0);
    w.hi.assign(n, static_cast<std::uint32_t>(m - 1));
    if (std::min(n, m) > std::max<std::size_t>(o.coarsestFrames, 2 * o.radius + 2)) {
        const Quiet coarser{halvedMask(quiet.a), halvedMask(quiet.b)};
        const std::vector<WarpCell> coarse =
            multiResolution(halved(a), halved(b), coarser, o, visited);
        w.lo.assign(n, static_cast<std::uint32_t>(m - 1));
        w.hi.assign(n, 0);
        const long long r = static_cast<long long>(o.radius);
        for (const WarpCell& c : coarse) {
            const long long i0 = std::max(0LL, 2LL * c.a - r);
            const long long i1 = std::min<long long>(n - 1, 2LL * c.a + 1 + r);
            const auto j0 = static_cast<std::uint32_t>(std::max(0LL, 2LL * c.b - r));
            const auto j1 =
                static_cast<std::uint32_t>(std::min<long long>(m - 1, 2LL * c.b + 1 + r));
            for (long long i = i0; i <= i1; ++i) {
                w.lo[i] = std::min(w.lo[i], j0);
                w.hi[i] = std::max(w.hi[i], j1);
            }
        }
    }
    std::vector<WarpCell> path = dtwInWindow(a, b, w, quiet, o.maxRun, visited);
    // No bounded path (one sequence far longer than maxRun + 1 times the other outside the
    // quiet frames, or a window the bound cannot cross): the unbounded one, which always exists.
    if (path.empty()) path = dtwInWindow(a, b, w, quiet, 0, visited);
    return path;
}

}  // namespace

std::vector<WarpCell> warpPath(const FeatureMatrix& a, const FeatureMatrix& b,
                               const WarpOptions& options, std::size_t* cellsVisited,
                               const WarpQuiet* quiet) {
    if (a.frames == 0 || b.frames == 0) throw std::invalid_argument("warp path: an empty sequence");
    if (a.dimension != b.dimension)
        throw std::invalid_argument("warp path: the sequences' dimensions differ");
    if (a.values.size() != a.frames * a.dimension || b.values.size() != b.frames * b.dimension)
        throw std::invalid_argument("warp path: a feature matrix of the wrong size");
    if (quiet && ((!quiet->a.empty() && quiet->a.size() != a.frames) ||
                  (!quiet->b.empty() && quiet->b.size() != b.frames)))
        throw std::invalid_argument("warp path: a quiet mask of the wrong size");
    if (cellsVisited) *cellsVisited = 0;
    const Quiet q = quiet ? Quiet{quiet->a, quiet->b} : Quiet{};
    return multiResolution(a, b, q, options, cellsVisited);
}

}  // namespace articula
