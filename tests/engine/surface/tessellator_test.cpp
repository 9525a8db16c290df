// The fast float tessellator against the exact double evaluator; mesh layout and seam.
#include "articula/surface/tessellator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>

#include "articula/head/head_model.hpp"

namespace articula {
namespace {

void expectMatchesExact(const SurfaceSpec& spec, const std::vector<glm::dvec3>& net, int su,
                        int sv) {
    const Tessellator t(spec, su, sv);
    const std::vector<float> out = t.evaluate(net);
    const BSplineSurface exact(spec, net);
    ASSERT_EQ(out.size(), std::size_t(6) * su * sv);
    for (int b = 0; b < sv; ++b)
        for (int a = 0; a < su; ++a) {
            const float* o = &out[6 * (a + su * b)];
            const double u = double(a) / su, v = double(b) / (sv - 1);
            const glm::dvec3 p = exact.evaluate(u, v).position, n = exact.normal(u, v);
            ASSERT_NEAR(o[0], p.x, 2e-5) << a << "," << b;
            ASSERT_NEAR(o[1], p.y, 2e-5);
            ASSERT_NEAR(o[2], p.z, 2e-5);
            ASSERT_FALSE(std::isnan(o[3]) || std::isnan(o[4]) || std::isnan(o[5]));
            ASSERT_NEAR(o[3], n.x, 2e-3) << a << "," << b;
            ASSERT_NEAR(o[4], n.y, 2e-3) << a << "," << b;
            ASSERT_NEAR(o[5], n.z, 2e-3) << a << "," << b;
        }
}

TEST(Tessellator, MatchesExactEvaluatorForEveryOrder) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    for (int ou = 2; ou <= 6; ++ou)
        for (int ov = 2; ov <= 6; ov += 2) {
            const int nu = 11, nv = 9;
            std::vector<glm::dvec3> net;
            for (int j = 0; j < nv; ++j)
                for (int i = 0; i < nu; ++i) {
                    const double a = 6.283185307 * i / nu, b = -1.4 + 2.8 * j / (nv - 1);
                    const double r = 1.0 + jitter(rng);
                    net.push_back({r * std::cos(b) * std::sin(a), r * std::sin(b),
                                   r * std::cos(b) * std::cos(a)});
                }
            expectMatchesExact({nu, nv, ou, ov}, net, 37, 23);
        }
}

TEST(Tessellator, DefaultHeadHasNoNaNAndMatchesExact) {
    const HeadModel head = makeDefaultHead();
    expectMatchesExact(head.spec, toCartesian(head.rest), 160, 120);
}

TEST(Tessellator, SeamIsWeldedAndTrianglesFaceOutward) {
    const HeadModel head = makeDefaultHead();
    const Tessellator t(head.spec, 64, 40);
    const auto idx = t.triangleIndices();
    ASSERT_EQ(idx.size(), std::size_t(6) * 64 * 39);
    const auto v = t.evaluate(toCartesian(head.rest));
    bool seamUsed = false;
    int outward = 0, total = 0;
    for (std::size_t k = 0; k < idx.size(); k += 3) {
        for (int c = 0; c < 3; ++c) ASSERT_LT(idx[k + c], std::uint32_t(t.vertexCount()));
        // A triangle joining the last column to column 0 exists: no crack at the seam.
        const int a0 = idx[k] % 64, a1 = idx[k + 1] % 64;
        seamUsed |= (a0 == 63 && a1 == 0);
        auto pos = [&](std::uint32_t i) { return glm::vec3(v[6 * i], v[6 * i + 1], v[6 * i + 2]); };
        const glm::vec3 n =
            glm::cross(pos(idx[k + 1]) - pos(idx[k]), pos(idx[k + 2]) - pos(idx[k]));
        const glm::vec3 vn(v[6 * idx[k] + 3], v[6 * idx[k] + 4], v[6 * idx[k] + 5]);
        if (glm::length(n) > 1e-9f) {
            ++total;
            outward += glm::dot(n, vn) > 0.0f;
        }
    }
    EXPECT_TRUE(seamUsed);
    EXPECT_GT(outward, total * 99 / 100) << "winding agrees with the analytic normals";
}

TEST(Tessellator, RefusesBadSampling) {
    EXPECT_THROW(Tessellator({8, 8, 4, 4}, 2, 10), std::invalid_argument);
    EXPECT_THROW(Tessellator({8, 8, 4, 4}, 10, 1), std::invalid_argument);
    EXPECT_THROW(Tessellator({8, 3, 4, 4}, 10, 10), std::invalid_argument);
    const Tessellator t({8, 8, 4, 4}, 10, 10);
    std::vector<glm::dvec3> wrongSize(10);
    EXPECT_THROW(t.evaluate(wrongSize), std::invalid_argument);
}

}  // namespace
}  // namespace articula
