#pragma once
// Closest points on the head surface: a dense sample of (u, v) in a k-d tree (nanoflann) for
// the start, then Gauss-Newton on |S(u, v) - p|^2 within a v range.
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "articula/surface/bspline_surface.hpp"

namespace articula::character {

struct Projection {
    double u = 0, v = 0;
    double distance = 0;
};

class SurfaceProjector {
  public:
    explicit SurfaceProjector(const BSplineSurface& surface);
    ~SurfaceProjector();
    // The closest point with v in [vmin, vmax].
    Projection project(const glm::dvec3& p, double vmin = 0.0, double vmax = 1.0) const;
    const BSplineSurface& surface() const { return surface_; }

  private:
    struct Tree;
    const BSplineSurface& surface_;
    std::vector<glm::dvec3> samples_;
    std::vector<std::pair<double, double>> params_;
    std::unique_ptr<Tree> tree_;
};

// The surface's frame at (u, v): unit du, n x du, unit normal n (columns).
struct Frame {
    glm::dvec3 position, e1, e2, n;
};
Frame surfaceFrame(const BSplineSurface& surface, double u, double v);

}  // namespace articula::character
