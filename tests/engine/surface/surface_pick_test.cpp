// Picking on the head surface (surface_pick.hpp): mesh hit refined onto the exact surface,
// and the (u, v) <-> control-grid position mapping used to place muscle centres.
#include "articula/surface/surface_pick.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "articula/head/head_model.hpp"
#include "articula/surface/bspline_basis.hpp"

namespace articula {
namespace {

struct Head {
    HeadModel model = makeDefaultHead();
    BSplineSurface surface{model.spec, toCartesian(model.rest)};
    Tessellator sampling{model.spec, 80, 60};
    std::vector<float> vertices = sampling.evaluate(surface.net());
};

double distanceToRay(const glm::dvec3& p, const Ray& ray) {
    const glm::dvec3 d = glm::normalize(ray.direction);
    const glm::dvec3 v = p - ray.origin;
    return glm::length(v - glm::dot(v, d) * d);
}

TEST(SurfacePick, RayAlongTheNormalFindsThatExactSurfacePoint) {
    const Head h;
    const ClampedBasis bv(h.model.spec.nv, h.model.spec.orderV);
    // Points on the forehead and the cheek, approached from outside along the normal: the
    // first surface the ray meets is the point itself.
    for (const auto& [u0, v0] : {std::pair{0.5, bv.greville(21)}, std::pair{0.58, bv.greville(18)},
                                 std::pair{0.43, bv.greville(23)}}) {
        const glm::dvec3 p = h.surface.evaluate(u0, v0).position;
        const glm::dvec3 n = h.surface.normal(u0, v0);
        const Ray ray{p + 3.0 * n, -n};
        const auto hit = pickSurface(h.surface, h.sampling, h.vertices, ray);
        ASSERT_TRUE(hit.has_value()) << u0 << " " << v0;
        EXPECT_NEAR(hit->u, u0, 1e-8);
        EXPECT_NEAR(hit->v, v0, 1e-8);
        EXPECT_NEAR(glm::length(hit->point - p), 0.0, 1e-8);
        EXPECT_NEAR(hit->distance, 3.0, 1e-8);
    }
}

TEST(SurfacePick, HitLiesOnTheRayAndOnTheExactSurface) {
    const Head h;
    for (double x : {-0.3, -0.1, 0.0, 0.12, 0.25})
        for (double y : {-0.4, -0.1, 0.2, 0.5}) {
            const Ray ray{{x, y, 10.0}, {0.0, 0.0, -2.0}};  // direction need not be unit
            const auto hit = pickSurface(h.surface, h.sampling, h.vertices, ray);
            ASSERT_TRUE(hit.has_value()) << x << " " << y;
            EXPECT_LT(distanceToRay(hit->point, ray), 1e-9);
            EXPECT_LT(glm::length(h.surface.evaluate(hit->u, hit->v).position - hit->point), 1e-9);
            EXPECT_GT(hit->point.z, 0.0) << "the front of the head is hit first";
            EXPECT_NEAR(glm::length(ray.origin + hit->distance * ray.direction - hit->point), 0.0,
                        1e-9);
            EXPECT_GE(hit->u, 0.0);
            EXPECT_LT(hit->u, 1.0);
        }
}

TEST(SurfacePick, MissesAndBadInput) {
    const Head h;
    EXPECT_FALSE(pickSurface(h.surface, h.sampling, h.vertices, {{5, 0, 10}, {0, 0, -1}}));
    EXPECT_FALSE(pickSurface(h.surface, h.sampling, h.vertices, {{0, 0, 10}, {0, 0, 1}}))
        << "the head is behind the ray";
    EXPECT_THROW(pickSurface(h.surface, h.sampling, h.vertices, {{0, 0, 10}, {0, 0, 0}}),
                 std::invalid_argument);
    const std::vector<float> tooFew(h.vertices.begin(), h.vertices.end() - 6);
    EXPECT_THROW(pickSurface(h.surface, h.sampling, tooFew, {{0, 0, 10}, {0, 0, -1}}),
                 std::invalid_argument);
}

TEST(GridPosition, ControlPointsSitAtTheirColumnsAndGrevilleAbscissae) {
    const SurfaceSpec spec{40, 30, 4, 4};
    const ClampedBasis bv(spec.nv, spec.orderV);
    for (int i : {0, 7, 20, 39})
        for (int j : {0, 1, 5, 14, 28, 29}) {
            const GridPosition g = gridPositionAt(spec, double(i) / spec.nu, bv.greville(j));
            EXPECT_NEAR(g.i, i, 1e-12);
            EXPECT_NEAR(g.j, j, 1e-12);
            const SurfaceParameter uv = surfaceParameterAt(spec, i, j);
            EXPECT_NEAR(uv.u, double(i) / spec.nu, 1e-15);
            EXPECT_NEAR(uv.v, bv.greville(j), 1e-15);
        }
    // Between rows j interpolates the abscissae linearly; the two maps are inverse.
    for (double i : {0.25, 13.5, 39.75})
        for (double j : {0.5, 10.3, 28.9}) {
            const SurfaceParameter uv = surfaceParameterAt(spec, i, j);
            const GridPosition g = gridPositionAt(spec, uv.u, uv.v);
            EXPECT_NEAR(g.i, i, 1e-9);
            EXPECT_NEAR(g.j, j, 1e-9);
        }
}

TEST(GridPosition, WrapsInUAndClampsInV) {
    const SurfaceSpec spec{40, 30, 4, 4};
    EXPECT_NEAR(gridPositionAt(spec, -0.25, 0.5).i, 30.0, 1e-12);
    EXPECT_NEAR(gridPositionAt(spec, 1.5, 0.5).i, 20.0, 1e-12);
    EXPECT_NEAR(gridPositionAt(spec, 1.0, 0.5).i, 0.0, 1e-12);
    EXPECT_EQ(gridPositionAt(spec, 0.5, -3.0).j, 0.0);
    EXPECT_EQ(gridPositionAt(spec, 0.5, 7.0).j, 29.0);
    EXPECT_NEAR(surfaceParameterAt(spec, -10.0, 3.0).u, 0.75, 1e-15);
    EXPECT_EQ(surfaceParameterAt(spec, 3.0, 40.0).v, 1.0);
    EXPECT_EQ(surfaceParameterAt(spec, 3.0, -1.0).v, 0.0);
}

}  // namespace
}  // namespace articula
