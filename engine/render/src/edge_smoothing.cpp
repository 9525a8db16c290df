#include "articula/render/edge_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace articula::render {

Image smoothEdges(const Image& in, const EdgeSmoothing& s) {
    const int w = in.width, h = in.height;
    if (w < 3 || h < 3) return in;
    // Luma (0..1) of every pixel, once: the pass reads each several times.
    std::vector<float> luma(std::size_t(w) * h);
    for (std::size_t k = 0; k < luma.size(); ++k) {
        const auto* p = &in.rgb[k * 3];
        luma[k] = (0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]) / 255.0f;
    }
    const auto L = [&](int x, int y) {
        x = std::clamp(x, 0, w - 1);
        y = std::clamp(y, 0, h - 1);
        return luma[std::size_t(y) * w + x];
    };
    Image out = in;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Inside the picture the neighbours are read directly (most pixels, and most are
            // left as they are); along its border they are clamped.
            const bool inner = x > 0 && y > 0 && x < w - 1 && y < h - 1;
            const float* at = &luma[std::size_t(y) * w + x];
            const float c = *at, n = inner ? at[-w] : L(x, y - 1),
                        south = inner ? at[w] : L(x, y + 1), e = inner ? at[1] : L(x + 1, y),
                        west = inner ? at[-1] : L(x - 1, y);
            const float lo = std::min({c, n, south, e, west}),
                        hi = std::max({c, n, south, e, west});
            const float range = hi - lo;
            if (range < std::max(s.edgeThresholdMin, hi * s.edgeThreshold)) continue;
            const float nw = L(x - 1, y - 1), ne = L(x + 1, y - 1), sw = L(x - 1, y + 1),
                        se = L(x + 1, y + 1);
            // A horizontal edge (luma changes going up or down) has the larger second
            // difference across rows.
            const float horizontal = std::abs(nw + sw - 2 * west) +
                                     2 * std::abs(n + south - 2 * c) + std::abs(ne + se - 2 * e);
            const float vertical = std::abs(nw + ne - 2 * n) + 2 * std::abs(west + e - 2 * c) +
                                   std::abs(sw + se - 2 * south);
            const bool isHorizontal = horizontal >= vertical;
            // The side of the edge: towards the neighbour with the steeper step.
            const float before = isHorizontal ? n : west, after = isHorizontal ? south : e;
            const float gradBefore = std::abs(before - c), gradAfter = std::abs(after - c);
            const bool towardsAfter = gradAfter >= gradBefore;
            const float across = towardsAfter ? after : before;
            const float gradient = std::max(gradBefore, gradAfter) * 0.25f;
            const float edgeLuma = 0.5f * (c + across);
            // Walk along the edge (x for a horizontal edge) on the line between this pixel and
            // its neighbour across, until the pair's mean luma leaves the edge's.
            const int ax = isHorizontal ? 0 : (towardsAfter ? 1 : -1);
            const int ay = isHorizontal ? (towardsAfter ? 1 : -1) : 0;
            const int dx = isHorizontal ? 1 : 0, dy = isHorizontal ? 0 : 1;
            const auto pairLuma = [&](int k) {
                return 0.5f * (L(x + k * dx, y + k * dy) + L(x + k * dx + ax, y + k * dy + ay)) -
                       edgeLuma;
            };
            int d1 = 1, d2 = 1;
            float end1 = pairLuma(-1), end2 = pairLuma(1);
            while (d1 < s.searchSteps && std::abs(end1) < gradient) end1 = pairLuma(-++d1);
            while (d2 < s.searchSteps && std::abs(end2) < gradient) end2 = pairLuma(++d2);
            // Blend only when the nearer end turns the way this pixel does (the staircase's
            // step is on this side): then by how near the end is.
            const bool nearerIs1 = d1 < d2;
            const float nearerEnd = nearerIs1 ? end1 : end2;
            const bool centreBelow = c - edgeLuma < 0.0f;
            const float edgeBlend = (nearerEnd < 0.0f) != centreBelow
                                        ? 0.5f - float(std::min(d1, d2)) / float(d1 + d2)
                                        : 0.0f;
            // Thin features: the 3x3 mean's distance from the centre, over the range.
            const float mean = (2 * (n + south + e + west) + nw + ne + sw + se) / 12.0f;
            const float t = std::clamp(std::abs(mean - c) / range, 0.0f, 1.0f);
            const float smooth = t * t * (3 - 2 * t);
            const float subBlend = smooth * smooth * s.subpixel;
            const float blend = std::max(edgeBlend, subBlend);
            if (blend <= 0.0f) continue;
            const auto* self = in.pixel(x, y);
            const auto* other =
                in.pixel(std::clamp(x + ax, 0, w - 1), std::clamp(y + ay, 0, h - 1));
            auto* dst = out.pixel(x, y);
            for (int k = 0; k < 3; ++k)
                dst[k] = std::uint8_t(std::lround(self[k] + (other[k] - self[k]) * blend));
        }
    return out;
}

}  // namespace articula::render
