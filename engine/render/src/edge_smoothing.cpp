#include "articula/render/edge_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace articula::render {
namespace {

// The luma plane, read either directly (a pixel far enough from the border that its whole
// neighbourhood and its walk along an edge stay inside) or clamped to the nearest pixel.
struct LumaPlane {
    const float* data;
    int w, h;
    float direct(int x, int y) const { return data[std::size_t(y) * w + x]; }
    float clamped(int x, int y) const {
        return data[std::size_t(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
    }
};

struct Direct {
    const LumaPlane& p;
    float operator()(int x, int y) const { return p.direct(x, y); }
};
struct Clamped {
    const LumaPlane& p;
    float operator()(int x, int y) const { return p.clamped(x, y); }
};

// Rounds a value in [0, 255] as std::lround does (half away from zero), without the call:
// float + 0.5 is exact in double.
std::uint8_t roundByte(float v) {
    return static_cast<std::uint8_t>(static_cast<int>(static_cast<double>(v) + 0.5));
}

// One pixel whose 4-neighbourhood was found to be an edge (its luma range `range`).
template <typename Read>
void smoothPixel(const Read& L, const Image& in, Image& out, const EdgeSmoothing& s, int x, int y,
                 float c, float n, float south, float e, float west, float range) {
    const int w = in.width, h = in.height;
    const float nw = L(x - 1, y - 1), ne = L(x + 1, y - 1), sw = L(x - 1, y + 1),
                se = L(x + 1, y + 1);
    // A horizontal edge (luma changes going up or down) has the larger second difference
    // across rows.
    const float horizontal =
        std::abs(nw + sw - 2 * west) + 2 * std::abs(n + south - 2 * c) + std::abs(ne + se - 2 * e);
    const float vertical =
        std::abs(nw + ne - 2 * n) + 2 * std::abs(west + e - 2 * c) + std::abs(sw + se - 2 * south);
    const bool isHorizontal = horizontal >= vertical;
    // The side of the edge: towards the neighbour with the steeper step.
    const float before = isHorizontal ? n : west, after = isHorizontal ? south : e;
    const float gradBefore = std::abs(before - c), gradAfter = std::abs(after - c);
    const bool towardsAfter = gradAfter >= gradBefore;
    const float across = towardsAfter ? after : before;
    const float gradient = std::max(gradBefore, gradAfter) * 0.25f;
    const float edgeLuma = 0.5f * (c + across);
    // Walk along the edge (x for a horizontal edge) on the line between this pixel and its
    // neighbour across, until the pair's mean luma leaves the edge's.
    const int ax = isHorizontal ? 0 : (towardsAfter ? 1 : -1);
    const int ay = isHorizontal ? (towardsAfter ? 1 : -1) : 0;
    const int dx = isHorizontal ? 1 : 0, dy = isHorizontal ? 0 : 1;
    const auto pairLuma = [&](int k) {
        return 0.5f * (L(x + k * dx, y + k * dy) + L(x + k * dx + ax, y + k * dy + ay)) - edgeLuma;
    };
    int d1 = 1, d2 = 1;
    float end1 = pairLuma(-1), end2 = pairLuma(1);
    while (d1 < s.searchSteps && std::abs(end1) < gradient) end1 = pairLuma(-++d1);
    while (d2 < s.searchSteps && std::abs(end2) < gradient) end2 = pairLuma(++d2);
    // Blend only when the nearer end turns the way this pixel does (the staircase's step is
    // on this side): then by how near the end is.
    const bool nearerIs1 = d1 < d2;
    const float nearerEnd = nearerIs1 ? end1 : end2;
    const bool centreBelow = c - edgeLuma < 0.0f;
    const float edgeBlend =
        (nearerEnd < 0.0f) != centreBelow ? 0.5f - float(std::min(d1, d2)) / float(d1 + d2) : 0.0f;
    // Thin features: the 3x3 mean's distance from the centre, over the range.
    const float mean = (2 * (n + south + e + west) + nw + ne + sw + se) / 12.0f;
    const float t = std::clamp(std::abs(mean - c) / range, 0.0f, 1.0f);
    const float smooth = t * t * (3 - 2 * t);
    const float subBlend = smooth * smooth * s.subpixel;
    const float blend = std::max(edgeBlend, subBlend);
    if (blend <= 0.0f) return;
    const auto* self = in.pixel(x, y);
    const auto* other = in.pixel(std::clamp(x + ax, 0, w - 1), std::clamp(y + ay, 0, h - 1));
    auto* dst = out.pixel(x, y);
    for (int k = 0; k < 3; ++k) dst[k] = roundByte(self[k] + (other[k] - self[k]) * blend);
}

// A pixel near the border: every read clamped.
void smoothBorderPixel(const LumaPlane& p, const Image& in, Image& out, const EdgeSmoothing& s,
                       int x, int y) {
    const float c = p.clamped(x, y), n = p.clamped(x, y - 1), south = p.clamped(x, y + 1),
                e = p.clamped(x + 1, y), west = p.clamped(x - 1, y);
    const float lo = std::min({c, n, south, e, west}), hi = std::max({c, n, south, e, west});
    const float range = hi - lo;
    if (range < std::max(s.edgeThresholdMin, hi * s.edgeThreshold)) return;
    smoothPixel(Clamped{p}, in, out, s, x, y, c, n, south, e, west, range);
}

}  // namespace

Image smoothEdges(const Image& in, const EdgeSmoothing& s) {
    const int w = in.width, h = in.height;
    if (w < 3 || h < 3) return in;
    // Luma (0..1) of every pixel, once: the pass reads each several times.
    std::vector<float> luma(std::size_t(w) * h);
    const std::uint8_t* rgb = in.rgb.data();
    for (std::size_t k = 0; k < luma.size(); ++k)
        luma[k] =
            (0.299f * rgb[k * 3] + 0.587f * rgb[k * 3 + 1] + 0.114f * rgb[k * 3 + 2]) / 255.0f;
    const LumaPlane plane{luma.data(), w, h};
    // Pixels this far from every border read their whole walk directly.
    const int margin = std::max(s.searchSteps, 1) + 1;
    Image out = in;
    std::vector<float> rangeOf(static_cast<std::size_t>(w));
    std::vector<std::uint8_t> edge(static_cast<std::size_t>(w));
    for (int y = 0; y < h; ++y) {
        if (y == 0 || y == h - 1) {
            for (int x = 0; x < w; ++x) smoothBorderPixel(plane, in, out, s, x, y);
            continue;
        }
        // Which pixels of the row are edges: one pass over the row, branch-free (most are
        // not, and are left as they are).
        const float* row = luma.data() + std::size_t(y) * w;
        for (int x = 1; x < w - 1; ++x) {
            const float c = row[x], n = row[x - w], south = row[x + w], e = row[x + 1],
                        west = row[x - 1];
            const float lo = std::min(std::min(std::min(c, n), std::min(south, e)), west);
            const float hi = std::max(std::max(std::max(c, n), std::max(south, e)), west);
            rangeOf[x] = hi - lo;
            edge[x] = hi - lo >= std::max(s.edgeThresholdMin, hi * s.edgeThreshold);
        }
        smoothBorderPixel(plane, in, out, s, 0, y);
        smoothBorderPixel(plane, in, out, s, w - 1, y);
        const bool rowInside = y >= margin && y < h - margin;
        for (int x = 1; x < w - 1; ++x) {
            if (!edge[x]) continue;
            const float c = row[x], n = row[x - w], south = row[x + w], e = row[x + 1],
                        west = row[x - 1];
            if (rowInside && x >= margin && x < w - margin)
                smoothPixel(Direct{plane}, in, out, s, x, y, c, n, south, e, west, rangeOf[x]);
            else
                smoothPixel(Clamped{plane}, in, out, s, x, y, c, n, south, e, west, rangeOf[x]);
        }
    }
    return out;
}

}  // namespace articula::render
