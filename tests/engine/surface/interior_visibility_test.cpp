// When may the renderer cull back faces: the conservative test against ray casting the
// tessellated head (a back face hit first means the inside shows).
#include "articula/surface/interior_visibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "articula/head/head_model.hpp"
#include "articula/surface/tessellator.hpp"

namespace articula {
namespace {

struct Mesh {
    std::vector<glm::dvec3> points;
    std::vector<std::uint32_t> triangles;
};

Mesh tessellate(const SurfaceSpec& spec, const std::vector<glm::dvec3>& net, int su, int sv) {
    const Tessellator t(spec, su, sv);
    const std::vector<float> v = t.evaluate(net);
    Mesh m;
    for (std::size_t k = 0; k < v.size(); k += 6) m.points.emplace_back(v[k], v[k + 1], v[k + 2]);
    m.triangles = t.triangleIndices();
    return m;
}

// Whether the nearest triangle a ray from eye along dir hits is seen from its back (the
// triangles are counter-clockwise from outside); nullopt when it hits nothing.
std::optional<bool> firstHitIsBack(const Mesh& m, const glm::dvec3& eye, const glm::dvec3& dir) {
    double best = 1e300;
    std::optional<bool> back;
    for (std::size_t k = 0; k + 2 < m.triangles.size(); k += 3) {
        const glm::dvec3 a = m.points[m.triangles[k]], b = m.points[m.triangles[k + 1]],
                         c = m.points[m.triangles[k + 2]];
        const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(dir, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-14) continue;
        const glm::dvec3 s = eye - a;
        const double u = glm::dot(s, p) / det;
        if (u < 0 || u > 1) continue;
        const glm::dvec3 q = glm::cross(s, e1);
        const double w = glm::dot(dir, q) / det;
        if (w < 0 || u + w > 1) continue;
        const double t = glm::dot(e2, q) / det;
        if (t > 1e-9 && t < best) {
            best = t;
            back = glm::dot(glm::cross(e1, e2), dir) > 0;
        }
    }
    return back;
}

// Whether any of a fan of rays from eye towards the head first hits a back face.
bool raysSeeInside(const Mesh& m, const glm::dvec3& eye, const glm::dvec3& target, int n) {
    const glm::dvec3 f = glm::normalize(target - eye);
    const glm::dvec3 r = glm::normalize(
        glm::cross(f, std::abs(f.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
    const glm::dvec3 up = glm::cross(r, f);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const double x = 0.7 * (2.0 * (a + 0.5) / n - 1), y = 0.7 * (2.0 * (b + 0.5) / n - 1);
            if (firstHitIsBack(m, eye, glm::normalize(f + x * r + y * up)).value_or(false))
                return true;
        }
    return false;
}

glm::dvec3 orbitEye(double yaw, double pitch, double distance) {
    return distance * glm::dvec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                 std::cos(pitch) * std::cos(yaw));
}

TEST(InteriorVisibility, DefaultHeadIsClosedFromEveryViewAboveTheNeck) {
    const HeadModel head = makeDefaultHead();
    const std::vector<glm::dvec3> net = toCartesian(head.rest);
    const Mesh mesh = tessellate(head.spec, net, 64, 48);
    int culled = 0;
    for (double pitch : {-0.6, -0.3, 0.0, 0.4, 1.2})
        for (double yaw : {0.0, 1.0, 2.2, 3.14, 4.4}) {
            const glm::dvec3 eye = orbitEye(yaw, pitch, 4.2);
            if (interiorVisibleFrom(head.spec, net, eye)) continue;
            ++culled;
            EXPECT_FALSE(raysSeeInside(mesh, eye, glm::dvec3(0, -0.3, 0), 14))
                << "culling would open a hole seen from yaw " << yaw << ", pitch " << pitch;
        }
    // Every view from level or above must allow culling, or the test proves nothing.
    EXPECT_GE(culled, 15);
}

TEST(InteriorVisibility, LookingUpTheNeckSeesInside) {
    const HeadModel head = makeDefaultHead();
    const std::vector<glm::dvec3> net = toCartesian(head.rest);
    const Mesh mesh = tessellate(head.spec, net, 64, 48);
    double neckY = 1e300;
    for (int i = 0; i < head.spec.nu; ++i) neckY = std::min(neckY, net[i].y);
    const glm::dvec3 eye(0.0, neckY - 3.0, 0.3);
    ASSERT_TRUE(raysSeeInside(mesh, eye, glm::dvec3(0, neckY, 0), 14));  // the reference works
    EXPECT_TRUE(interiorVisibleFrom(head.spec, net, eye));
}

TEST(InteriorVisibility, EyeInsideTheHeadSeesInside) {
    const HeadModel head = makeDefaultHead();
    const std::vector<glm::dvec3> net = toCartesian(head.rest);
    EXPECT_TRUE(interiorVisibleFrom(head.spec, net, glm::dvec3(0.0, 0.2, 0.0)));
}

TEST(InteriorVisibility, AnOpenCrownIsSeenFromAbove) {
    // A tube open at both ends: from high above, the top opening shows the inside.
    const SurfaceSpec spec{12, 6, 4, 4};
    std::vector<glm::dvec3> net;
    for (int j = 0; j < spec.nv; ++j)
        for (int i = 0; i < spec.nu; ++i) {
            const double a = 2.0 * M_PI * i / spec.nu;
            net.emplace_back(std::sin(a), j * 0.5, std::cos(a));
        }
    EXPECT_TRUE(interiorVisibleFrom(spec, net, glm::dvec3(0.0, 20.0, 0.1)));
    EXPECT_TRUE(interiorVisibleFrom(spec, net, glm::dvec3(0.0, -20.0, 0.1)));
    // From the side the eye lies between the rims' planes, on the interior side of both.
    EXPECT_FALSE(interiorVisibleFrom(spec, net, glm::dvec3(10.0, 1.2, 0.0)));
}

TEST(InteriorVisibility, MisSizedNetIsTreatedAsVisible) {
    const SurfaceSpec spec{12, 6, 4, 4};
    EXPECT_TRUE(interiorVisibleFrom(spec, {}, glm::dvec3(0, 0, 10)));
}

}  // namespace
}  // namespace articula
