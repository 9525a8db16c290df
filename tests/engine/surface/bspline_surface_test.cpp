// The exact surface evaluator: seam continuity, clamped ends, normals, refusal of bad nets.
#include "articula/surface/bspline_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>

#include "articula/head/head_model.hpp"
#include "articula/surface/spherical.hpp"

namespace articula {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A lumpy sphere-like net (BENCH.md's head formula) with random jitter.
std::vector<glm::dvec3> lumpyNet(int nu, int nv, unsigned seed, double jitter = 0.05) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> noise(-jitter, jitter);
    std::vector<glm::dvec3> net;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const double a = 2 * kPi * i / nu, b = -kPi / 2 * 0.95 + 0.95 * kPi * j / (nv - 1);
            const double r = 1 + 0.05 * std::sin(3 * a) * std::cos(2 * b) + noise(rng);
            net.push_back(toCartesian(Spherical{a, b, r}));
        }
    return net;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol, const char* what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(BSplineSurface, MatchesTextbookTensorProduct) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> param(0.0, 1.0);
    for (int ou = 2; ou <= 6; ++ou)
        for (int ov = 2; ov <= 6; ++ov) {
            const int nu = ou + 3, nv = ov + 2;
            const auto net = lumpyNet(nu, nv, ou * 7 + ov, 0.2);
            const BSplineSurface s({nu, nv, ou, ov}, net);
            const auto knots = clampedKnots(nv, ov);
            for (int t = 0; t < 6; ++t) {
                const double u = param(rng), v = t == 0 ? 1.0 : param(rng);
                glm::dvec3 ref{0.0};
                for (int j = 0; j < nv; ++j)
                    for (int i = 0; i < nu; ++i)
                        ref += coxDeBoorPeriodic(nu, ou, i, u) * coxDeBoor(knots, j, ov, v) *
                               net[i + nu * j];
                expectNear(s.evaluate(u, v).position, ref, 1e-12, "position");
            }
        }
}

TEST(BSplineSurface, IsC2AcrossTheSeam) {
    const auto net = lumpyNet(12, 9, 5, 0.2);
    const BSplineSurface s({12, 9, 4, 4}, net);
    for (double v : {0.0, 0.3, 0.77, 1.0}) {
        const SurfacePoint left = s.evaluate(1.0 - 1e-9, v), right = s.evaluate(1e-9, v);
        expectNear(left.position, right.position, 1e-7, "value");
        expectNear(left.du, right.du, 1e-6, "du");
        expectNear(left.duu, right.duu, 1e-5, "duu");
        expectNear(left.dv, right.dv, 1e-6, "dv");
        expectNear(s.evaluate(1.0, v).position, s.evaluate(0.0, v).position, 1e-14, "wrap");
    }
}

TEST(BSplineSurface, ClampedEndsLieOnTheFirstAndLastRowCurves) {
    const int nu = 10, nv = 7;
    const auto net = lumpyNet(nu, nv, 9, 0.2);
    const BSplineSurface s({nu, nv, 4, 4}, net);
    for (double u : {0.0, 0.13, 0.5, 0.99}) {
        glm::dvec3 bottom{0.0}, top{0.0};
        for (int i = 0; i < nu; ++i) {
            bottom += coxDeBoorPeriodic(nu, 4, i, u) * net[i];
            top += coxDeBoorPeriodic(nu, 4, i, u) * net[i + nu * (nv - 1)];
        }
        expectNear(s.evaluate(u, 0.0).position, bottom, 1e-12, "v = 0");
        expectNear(s.evaluate(u, 1.0).position, top, 1e-12, "v = 1");
    }
}

TEST(BSplineSurface, NormalsAreOrthogonalAndOutward) {
    const auto net = lumpyNet(16, 12, 1);
    const BSplineSurface s({16, 12, 4, 4}, net);
    for (int a = 0; a < 20; ++a)
        for (int b = 0; b <= 10; ++b) {
            const double u = a / 20.0, v = b / 10.0;
            const SurfacePoint p = s.evaluate(u, v);
            const glm::dvec3 n = s.normal(u, v);
            EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
            EXPECT_NEAR(glm::dot(n, glm::normalize(p.du)), 0.0, 1e-10);
            EXPECT_NEAR(glm::dot(n, glm::normalize(p.dv)), 0.0, 1e-10);
            EXPECT_GT(glm::dot(n, glm::normalize(p.position)), 0.2) << u << " " << v;
        }
}

TEST(BSplineSurface, PoleRowGetsTheLimitNormal) {
    // A sphere whose crown row collapses to a pole, with the ring below level with the pole
    // (so the crown has a tangent plane: y = 1).
    std::vector<glm::dvec3> net;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 12; ++i) {
            const double a = 2 * kPi * i / 12;
            net.push_back(j == 6 ? glm::dvec3(0.2 * std::sin(a), 1.0, 0.2 * std::cos(a))
                                 : toCartesian(Spherical{a, -1.2 + (kPi / 2 + 1.2) * j / 7, 1.0}));
        }
    const BSplineSurface s({12, 8, 4, 4}, net);
    for (double u : {0.0, 0.3, 0.6}) {
        const glm::dvec3 n = s.normal(u, 1.0);
        EXPECT_FALSE(std::isnan(n.x) || std::isnan(n.y) || std::isnan(n.z));
        EXPECT_GT(n.y, 0.999999);
    }
}

TEST(BSplineSurface, DefaultHeadNormalsPointOutOfTheFace) {
    const HeadModel head = makeDefaultHead();
    const BSplineSurface s(head.spec, toCartesian(head.rest));
    for (const char* name : {landmark::kNoseTip, landmark::kChin, landmark::kUpperLip}) {
        const Landmark* l = head.findLandmark(name);
        ASSERT_NE(l, nullptr) << name;
        EXPECT_GT(s.normal(l->u, l->v).z, 0.5) << name;
        EXPECT_GT(s.evaluate(l->u, l->v).position.z, 0.7) << name << " is on the face (+z)";
    }
    EXPECT_LT(s.normal(0.0, 0.5).z, -0.9) << "the seam u = 0 is at the back";
}

TEST(Spherical, RoundTrip) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> a(-kPi + 1e-9, kPi), b(-kPi / 2 + 1e-6, kPi / 2 - 1e-6),
        r(0.1, 3.0);
    for (int k = 0; k < 1000; ++k) {
        const Spherical s{a(rng), b(rng), r(rng)};
        const Spherical back = toSpherical(toCartesian(s));
        EXPECT_NEAR(back.alpha, s.alpha, 1e-12);
        EXPECT_NEAR(back.beta, s.beta, 1e-12);
        EXPECT_NEAR(back.r, s.r, 1e-12);
    }
    const glm::dvec3 front = toCartesian({0.0, 0.0, 2.0});
    EXPECT_NEAR(front.z, 2.0, 1e-15);
    const glm::dvec3 left = toCartesian({kPi / 2, 0.0, 1.0});
    EXPECT_NEAR(left.x, 1.0, 1e-15);
    EXPECT_NEAR(toCartesian({0.0, kPi / 2, 1.0}).y, 1.0, 1e-15);
}

TEST(BSplineSurface, RefusesInvalidNets) {
    auto message = [](SurfaceSpec spec, std::vector<glm::dvec3> net) {
        try {
            BSplineSurface s(spec, std::move(net));
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(message({0, 0, 4, 4}, {}), "the control net is empty (0x0)");
    EXPECT_EQ(message({3, 8, 4, 4}, std::vector<glm::dvec3>(24)),
              "order in u (4) is larger than the 3 control columns");
    EXPECT_EQ(message({8, 3, 4, 4}, std::vector<glm::dvec3>(24)),
              "order in v (4) is larger than the 3 control rows");
    EXPECT_EQ(message({257, 8, 4, 4}, std::vector<glm::dvec3>(257 * 8)),
              "the control net 257x8 is larger than 256x256");
    EXPECT_EQ(message({8, 8, 7, 4}, std::vector<glm::dvec3>(64)),
              "order in u must be in 2..6, got 7");
    EXPECT_EQ(message({8, 8, 4, 4}, std::vector<glm::dvec3>(63)),
              "the control net has 63 points, expected 64 (8x8)");
    std::vector<glm::dvec3> nan(64);
    nan[3 + 8 * 2].y = std::nan("");
    EXPECT_EQ(message({8, 8, 4, 4}, nan), "control point (i=3, j=2) is not finite");
    EXPECT_EQ(message({256, 256, 6, 6}, std::vector<glm::dvec3>(256 * 256)), "accepted");
    EXPECT_EQ(message({4, 4, 4, 4}, std::vector<glm::dvec3>(16)), "accepted");
}

}  // namespace
}  // namespace articula
