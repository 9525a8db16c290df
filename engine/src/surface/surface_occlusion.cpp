#include "articula/surface/surface_occlusion.hpp"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <stdexcept>
#include <string>

#include "ray_triangle.hpp"

namespace articula {
namespace {

constexpr int kBlockColumns = 8;

// Whether the segment o + t d, t in [0, tMax], meets the box [lo, hi] (slab test).
bool segmentMeetsBox(const glm::dvec3& o, const glm::dvec3& d, double tMax, const glm::dvec3& lo,
                     const glm::dvec3& hi) {
    double t0 = 0.0, t1 = tMax;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) {
            if (o[k] < lo[k] || o[k] > hi[k]) return false;
            continue;
        }
        double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1) return false;
    }
    return true;
}

}  // namespace

SurfaceOcclusion::SurfaceOcclusion(const Tessellator& sampling, std::span<const float> vertices)
    : su_(sampling.su()), sv_(sampling.sv()) {
    if (vertices.size() != std::size_t(sampling.vertexCount()) * kFloatsPerVertex)
        throw std::invalid_argument("SurfaceOcclusion: expected " +
                                    std::to_string(sampling.vertexCount() * kFloatsPerVertex) +
                                    " vertex floats, got " + std::to_string(vertices.size()));
    points_.reserve(std::size_t(su_) * sv_);
    for (std::size_t k = 0; k < vertices.size(); k += kFloatsPerVertex)
        points_.emplace_back(vertices[k], vertices[k + 1], vertices[k + 2]);
    blocksPerBand_ = (su_ + kBlockColumns - 1) / kBlockColumns;
    for (int b = 0; b + 1 < sv_; ++b) {
        Box band{points_[su_ * b], points_[su_ * b]};
        for (int a0 = 0; a0 < su_; a0 += kBlockColumns) {
            Block block{{points_[a0 + su_ * b], points_[a0 + su_ * b]},
                        a0,
                        std::min(su_, a0 + kBlockColumns)};
            for (int a = a0; a <= block.a1; ++a)  // the block's last quad reaches column a1
                for (int row = b; row <= b + 1; ++row) {
                    const glm::dvec3& p = points_[a % su_ + su_ * row];
                    block.box.lo = glm::min(block.box.lo, p);
                    block.box.hi = glm::max(block.box.hi, p);
                }
            band.lo = glm::min(band.lo, block.box.lo);
            band.hi = glm::max(band.hi, block.box.hi);
            blocks_.push_back(block);
        }
        bands_.push_back(band);
    }
}

bool SurfaceOcclusion::visible(const glm::dvec3& eye, const glm::dvec3& point,
                               double tolerance) const {
    const glm::dvec3 d = point - eye;
    const double length = glm::length(d);
    if (length <= tolerance) return true;
    const double tMax = 1.0 - tolerance / length;  // along d: the point itself is at t = 1
    auto at = [&](int a, int b) -> const glm::dvec3& { return points_[a % su_ + su_ * b]; };
    for (int b = 0; b < int(bands_.size()); ++b) {
        if (!segmentMeetsBox(eye, d, tMax, bands_[b].lo, bands_[b].hi)) continue;
        for (int k = 0; k < blocksPerBand_; ++k) {
            const Block& block = blocks_[std::size_t(b) * blocksPerBand_ + k];
            if (!segmentMeetsBox(eye, d, tMax, block.box.lo, block.box.hi)) continue;
            for (int a = block.a0; a < block.a1; ++a) {
                double t, b1, b2;
                if (detail::intersectTriangle(eye, d, at(a, b), at(a + 1, b), at(a + 1, b + 1), t,
                                              b1, b2) &&
                    t < tMax)
                    return false;
                if (detail::intersectTriangle(eye, d, at(a, b), at(a + 1, b + 1), at(a, b + 1), t,
                                              b1, b2) &&
                    t < tMax)
                    return false;
            }
        }
    }
    return true;
}

}  // namespace articula
