#include "surface_projection.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <nanoflann.hpp>

namespace articula::character {

namespace {
struct Cloud {
    const std::vector<glm::dvec3>* points;
    std::size_t kdtree_get_point_count() const { return points->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i][int(d)]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
        return false;
    }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3>;
constexpr int kSamplesU = 320, kSamplesV = 240;
}  // namespace

struct SurfaceProjector::Tree {
    Cloud cloud;
    KdTree index;
    explicit Tree(const std::vector<glm::dvec3>& p)
        : cloud{&p}, index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
        index.buildIndex();
    }
};

SurfaceProjector::SurfaceProjector(const BSplineSurface& surface) : surface_(surface) {
    samples_.reserve(kSamplesU * (kSamplesV + 1));
    for (int b = 0; b <= kSamplesV; ++b)
        for (int a = 0; a < kSamplesU; ++a) {
            const double u = double(a) / kSamplesU, v = double(b) / kSamplesV;
            samples_.push_back(surface.evaluate(u, v).position);
            params_.push_back({u, v});
        }
    tree_ = std::make_unique<Tree>(samples_);
}

SurfaceProjector::~SurfaceProjector() = default;

Projection SurfaceProjector::project(const glm::dvec3& p, double vmin, double vmax) const {
    constexpr std::size_t kNeighbours = 24;
    unsigned idx[kNeighbours];
    double d2[kNeighbours];
    const double q[3] = {p.x, p.y, p.z};
    const std::size_t found = tree_->index.knnSearch(q, kNeighbours, idx, d2);
    double u = -1, v = -1;
    for (std::size_t k = 0; k < found; ++k)
        if (params_[idx[k]].second >= vmin - 1e-9 && params_[idx[k]].second <= vmax + 1e-9) {
            u = params_[idx[k]].first;
            v = params_[idx[k]].second;
            break;
        }
    if (u < 0) {  // the range is not near: search its samples alone
        double best = 1e300;
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            if (params_[k].second < vmin - 1e-9 || params_[k].second > vmax + 1e-9) continue;
            const glm::dvec3 d = samples_[k] - p;
            if (glm::dot(d, d) < best)
                best = glm::dot(d, d), u = params_[k].first, v = params_[k].second;
        }
        if (u < 0) u = 0, v = std::clamp(0.5 * (vmin + vmax), 0.0, 1.0);
    }
    for (int it = 0; it < 8; ++it) {
        const SurfacePoint s = surface_.evaluate(u, v);
        const glm::dvec3 r = p - s.position;
        const double a = glm::dot(s.du, s.du), b = glm::dot(s.du, s.dv), c = glm::dot(s.dv, s.dv);
        const double ru = glm::dot(s.du, r), rv = glm::dot(s.dv, r);
        const double det = a * c - b * b;
        if (!(det > 1e-18)) break;
        double du = (c * ru - b * rv) / det, dv = (a * rv - b * ru) / det;
        // Steps of at most a few samples keep Gauss-Newton in its basin.
        du = std::clamp(du, -2.0 / kSamplesU, 2.0 / kSamplesU);
        dv = std::clamp(dv, -2.0 / kSamplesV, 2.0 / kSamplesV);
        u = u + du;
        u -= std::floor(u);
        v = std::clamp(v + dv, std::max(0.0, vmin), std::min(1.0, vmax));
        if (std::abs(du) < 1e-9 && std::abs(dv) < 1e-9) break;
    }
    return {u, v, glm::length(p - surface_.evaluate(u, v).position)};
}

Frame surfaceFrame(const BSplineSurface& surface, double u, double v) {
    const SurfacePoint s = surface.evaluate(u, v);
    Frame f;
    f.position = s.position;
    f.n = surface.normal(u, v);
    glm::dvec3 e1 = s.du - glm::dot(s.du, f.n) * f.n;
    const double len = glm::length(e1);
    e1 = len > 1e-12 ? e1 / len : glm::dvec3(1, 0, 0);
    f.e1 = e1;
    f.e2 = glm::cross(f.n, e1);
    return f;
}

}  // namespace articula::character
