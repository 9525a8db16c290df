// Occlusion by the tessellated head: blocked segments against testing every triangle, and
// what a user looking at the face can and cannot see.
#include "articula/surface/surface_occlusion.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <random>

#include "articula/head/head_model.hpp"
#include "articula/surface/bspline_surface.hpp"

namespace articula {
namespace {

struct Fixture {
    HeadModel head = makeDefaultHead();
    std::vector<glm::dvec3> net = toCartesian(head.rest);
    Tessellator sampling{head.spec, 80, 60};
    std::vector<float> vertices = sampling.evaluate(net);
    SurfaceOcclusion occlusion{sampling, vertices};
};

// The reference: every triangle of the mesh, no boxes.
bool bruteVisible(const Fixture& f, const glm::dvec3& eye, const glm::dvec3& point, double tol) {
    const std::vector<std::uint32_t> tri = f.sampling.triangleIndices();
    auto p = [&](std::uint32_t k) {
        return glm::dvec3(f.vertices[6 * k], f.vertices[6 * k + 1], f.vertices[6 * k + 2]);
    };
    const glm::dvec3 d = point - eye;
    const double tMax = 1.0 - tol / glm::length(d);
    for (std::size_t k = 0; k < tri.size(); k += 3) {
        const glm::dvec3 a = p(tri[k]), e1 = p(tri[k + 1]) - a, e2 = p(tri[k + 2]) - a;
        const glm::dvec3 h = glm::cross(d, e2);
        const double det = glm::dot(e1, h);
        if (std::abs(det) < 1e-18) continue;
        const glm::dvec3 s = eye - a, q = glm::cross(s, e1);
        const double u = glm::dot(s, h) / det, w = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
        if (u >= 0 && w >= 0 && u + w <= 1 && t > 0 && t < tMax) return false;
    }
    return true;
}

TEST(SurfaceOcclusion, AgreesWithTestingEveryTriangle) {
    const Fixture f;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), unit(-1.0, 1.0);
    int hidden = 0, shown = 0;
    for (int n = 0; n < 300; ++n) {
        const double a = angle(rng);
        const glm::dvec3 eye(4.0 * std::sin(a), 1.5 * unit(rng), 4.0 * std::cos(a));
        const glm::dvec3 point = f.net[std::size_t(rng() % f.net.size())];
        const bool v = f.occlusion.visible(eye, point, 0.01);
        ASSERT_EQ(v, bruteVisible(f, eye, point, 0.01)) << "sample " << n;
        (v ? shown : hidden)++;
    }
    EXPECT_GT(hidden, 30);  // both outcomes are exercised
    EXPECT_GT(shown, 30);
}

TEST(SurfaceOcclusion, FromTheFrontTheFaceShowsAndTheMouthInsideDoesNot) {
    const Fixture f;
    const glm::dvec3 eye(0.0, 0.0, 4.2);
    const BSplineSurface surface(f.head.spec, f.net);
    const Landmark* nose = f.head.findLandmark(landmark::kNoseTip);
    ASSERT_NE(nose, nullptr);
    EXPECT_TRUE(f.occlusion.visible(eye, surface.evaluate(nose->u, nose->v).position, 0.02));
    // The back of the head (the u = 0 seam at mid height) is behind the face.
    EXPECT_FALSE(f.occlusion.visible(eye, surface.evaluate(0.0, 0.5).position, 0.02));
    // The midline's mouth-cavity control points (rows 9-11) sit behind the closed lips.
    const int mid = f.head.midlineColumn();
    for (int j = 9; j <= 11; ++j)
        EXPECT_FALSE(f.occlusion.visible(eye, f.net[mid + f.head.spec.nu * j], 0.02)) << j;
    // The forehead's control point lies outside the convex surface: visible.
    EXPECT_TRUE(f.occlusion.visible(eye, f.net[mid + f.head.spec.nu * 24], 0.02));
}

TEST(SurfaceOcclusion, RejectsMisSizedVertices) {
    const HeadModel head = makeDefaultHead();
    const Tessellator sampling(head.spec, 20, 10);
    const std::vector<float> few(12, 0.0f);
    EXPECT_THROW(SurfaceOcclusion(sampling, few), std::invalid_argument);
}

}  // namespace
}  // namespace articula
