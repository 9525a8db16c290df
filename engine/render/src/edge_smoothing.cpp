#include "articula/render/edge_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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

// The luma (0..1) of the pixels in rows [y0, y1), columns [x0, x1).
void computeLuma(const Image& in, std::vector<float>& luma, int x0, int x1, int y0, int y1) {
    const std::uint8_t* rgb = in.rgb.data();
    for (int y = y0; y < y1; ++y)
        for (std::size_t k = std::size_t(y) * in.width + x0, end = std::size_t(y) * in.width + x1;
             k < end; ++k)
            luma[k] =
                (0.299f * rgb[k * 3] + 0.587f * rgb[k * 3 + 1] + 0.114f * rgb[k * 3 + 2]) / 255.0f;
}

// Smooths the pixels of rows [y0, y1), columns [x0, x1) from `in` into `out`, which holds
// `in`'s pixels there; `luma` is every pixel's (the pass reads each several times).
void smoothBox(const Image& in, const std::vector<float>& luma, Image& out, const EdgeSmoothing& s,
               int x0, int x1, int y0, int y1) {
    const int w = in.width, h = in.height;
    const LumaPlane plane{luma.data(), w, h};
    // Pixels this far from every border read their whole walk directly.
    const int margin = std::max(s.searchSteps, 1) + 1;
    std::vector<float> rangeOf(static_cast<std::size_t>(w));
    std::vector<std::uint8_t> edge(static_cast<std::size_t>(w));
    const int inner0 = std::max(x0, 1), inner1 = std::min(x1, w - 1);
    for (int y = y0; y < y1; ++y) {
        if (y == 0 || y == h - 1) {
            for (int x = x0; x < x1; ++x) smoothBorderPixel(plane, in, out, s, x, y);
            continue;
        }
        // Which pixels of the row are edges: one pass over the row, branch-free (most are
        // not, and are left as they are).
        const float* row = luma.data() + std::size_t(y) * w;
        for (int x = inner0; x < inner1; ++x) {
            const float c = row[x], n = row[x - w], south = row[x + w], e = row[x + 1],
                        west = row[x - 1];
            const float lo = std::min(std::min(std::min(c, n), std::min(south, e)), west);
            const float hi = std::max(std::max(std::max(c, n), std::max(south, e)), west);
            rangeOf[x] = hi - lo;
            edge[x] = hi - lo >= std::max(s.edgeThresholdMin, hi * s.edgeThreshold);
        }
        if (x0 == 0) smoothBorderPixel(plane, in, out, s, 0, y);
        if (x1 == w) smoothBorderPixel(plane, in, out, s, w - 1, y);
        const bool rowInside = y >= margin && y < h - margin;
        for (int x = inner0; x < inner1; ++x) {
            if (!edge[x]) continue;
            const float c = row[x], n = row[x - w], south = row[x + w], e = row[x + 1],
                        west = row[x - 1];
            if (rowInside && x >= margin && x < w - margin)
                smoothPixel(Direct{plane}, in, out, s, x, y, c, n, south, e, west, rangeOf[x]);
            else
                smoothPixel(Clamped{plane}, in, out, s, x, y, c, n, south, e, west, rangeOf[x]);
        }
    }
}

}  // namespace

Image smoothEdges(const Image& in, const EdgeSmoothing& s) {
    const int w = in.width, h = in.height;
    if (w < 3 || h < 3) return in;
    std::vector<float> luma(std::size_t(w) * h);
    computeLuma(in, luma, 0, w, 0, h);
    Image out = in;
    smoothBox(in, luma, out, s, 0, w, 0, h);
    return out;
}

EdgeSmoother::EdgeSmoother(const EdgeSmoothing& settings) : settings_(settings) {}

Image EdgeSmoother::smooth(const Image& frame) {
    const int w = frame.width, h = frame.height;
    if (w < 3 || h < 3) return frame;
    const std::size_t rowBytes = std::size_t(w) * 3;
    int x0 = 0, x1 = w, y0 = 0, y1 = h;  // what changed since the last frame
    if (last_.width == w && last_.height == h && last_.rgb.size() == frame.rgb.size()) {
        y0 = h;
        y1 = -1;
        x0 = w;
        x1 = -1;
        for (int y = 0; y < h; ++y) {
            const std::uint8_t* a = frame.rgb.data() + y * rowBytes;
            const std::uint8_t* b = last_.rgb.data() + y * rowBytes;
            if (std::memcmp(a, b, rowBytes) == 0) continue;
            y0 = std::min(y0, y);
            y1 = y;
            std::size_t first = 0, end = rowBytes;
            while (a[first] == b[first]) ++first;
            while (a[end - 1] == b[end - 1]) --end;
            x0 = std::min(x0, int(first / 3));
            x1 = std::max(x1, int((end - 1) / 3));
        }
        if (y1 < 0) return smoothed_;  // the same picture
        ++x1;
        ++y1;
    } else {
        luma_.assign(std::size_t(w) * h, 0.0f);
        smoothed_ = frame;
    }
    computeLuma(frame, luma_, x0, x1, y0, y1);
    // A pixel's result reads the luma at most this far away (the walk along an edge and its
    // neighbour across) and the colour of its neighbour across: outside the changed box grown
    // by it, the last result stands.
    const int reach = std::max(settings_.searchSteps, 1) + 1;
    x0 = std::max(x0 - reach, 0);
    y0 = std::max(y0 - reach, 0);
    x1 = std::min(x1 + reach, w);
    y1 = std::min(y1 + reach, h);
    for (int y = y0; y < y1; ++y)
        std::memcpy(smoothed_.pixel(x0, y), frame.pixel(x0, y), std::size_t(x1 - x0) * 3);
    smoothBox(frame, luma_, smoothed_, settings_, x0, x1, y0, y1);
    last_ = frame;
    return smoothed_;
}

}  // namespace articula::render
