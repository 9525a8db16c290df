// The orbit camera's maths: depth arithmetic against its own projection matrix, and the maps
// between the world and a viewport's pixels (project, unproject, view rays, drag offsets).
#include "articula/render/camera.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace articula::render {
namespace {

float ndcDepth(const Camera& c, float viewDepth) {
    const glm::vec4 clip = c.projection(1.0f) * glm::vec4(0.0f, 0.0f, -viewDepth, 1.0f);
    return clip.z / clip.w;
}

TEST(Camera, WorldDepthOfNdcOffsetMatchesTheProjection) {
    for (float distance : {1.0f, 4.2f, 12.0f}) {
        Camera c;
        c.distance = distance;
        for (float depth : {0.5f * distance, distance, 2.0f * distance}) {
            const float world = c.worldDepthOfNdcOffset(0.002f, depth);
            ASSERT_GT(world, 0.0f);
            // Moving a point by that much changes its normalized depth by the offset (to first
            // order: the step is small against the depth).
            EXPECT_NEAR(ndcDepth(c, depth) - ndcDepth(c, depth - world), 0.002f, 0.0002f)
                << "distance " << distance << ", depth " << depth;
        }
    }
    // At the default distance the net's bias is about 5 hundredths of the head's radius.
    const Camera c;
    EXPECT_NEAR(c.worldDepthOfNdcOffset(0.002f, 3.4f), 0.055f, 0.005f);
}

// Cameras at odd angles, distances and targets, and a viewport that is not at the origin.
std::vector<Camera> someCameras() {
    std::vector<Camera> out = {Camera::preset(ViewPreset::Front),
                               Camera::preset(ViewPreset::ThreeQuarter),
                               Camera::preset(ViewPreset::Side)};
    Camera c;
    c.target = {0.3f, -0.2f, 0.1f};
    c.yaw = -2.1f;
    c.pitch = -0.7f;
    c.distance = 7.5f;
    c.fovY = 0.9f;
    out.push_back(c);
    return out;
}

constexpr ViewportRect kViewport{290.0, 19.0, 650.0, 466.0};

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Camera, ProjectUndoesUnproject) {
    for (const Camera& c : someCameras())
        for (double px : {kViewport.x, kViewport.x + 123.5, kViewport.x + kViewport.width})
            for (double py : {kViewport.y, kViewport.y + 300.25, kViewport.y + kViewport.height})
                for (double depth : {-1.0, -0.3, 0.5, 0.99}) {
                    const glm::dvec3 world = c.unproject({px, py}, depth, kViewport);
                    const Projection p = c.project(world, kViewport);
                    ASSERT_TRUE(p.inFront);
                    EXPECT_NEAR(p.pixel.x, px, 1e-6);
                    EXPECT_NEAR(p.pixel.y, py, 1e-6);
                    EXPECT_NEAR(p.depth, depth, 1e-6);
                }
}

TEST(Camera, UnprojectUndoesProject) {
    for (const Camera& c : someCameras())
        for (const glm::dvec3 p : {glm::dvec3(0.0), glm::dvec3(0.4, -0.3, 0.9),
                                   glm::dvec3(c.target) + 0.5 * c.right()}) {
            const Projection q = c.project(p, kViewport);
            ASSERT_TRUE(q.inFront);
            expectNear(c.unproject(q.pixel, q.depth, kViewport), p, 1e-6);
        }
}

TEST(Camera, TheTargetIsAtTheViewportCentreAtTheCameraDistance) {
    for (const Camera& c : someCameras()) {
        const Projection p = c.project(glm::dvec3(c.target), kViewport);
        ASSERT_TRUE(p.inFront);
        // To the float precision of the GL matrices (the target is on the view axis exactly).
        EXPECT_NEAR(p.pixel.x, kViewport.x + kViewport.width / 2, 1e-4);
        EXPECT_NEAR(p.pixel.y, kViewport.y + kViewport.height / 2, 1e-4);
        EXPECT_NEAR(c.viewDepth(glm::dvec3(c.target)), c.distance, 1e-5);
    }
}

TEST(Camera, TheRayThroughTheCentrePixelIsTheForwardAxis) {
    for (const Camera& c : someCameras()) {
        const glm::dvec2 centre{kViewport.x + kViewport.width / 2,
                                kViewport.y + kViewport.height / 2};
        const Ray r = c.viewRay(centre, kViewport);
        expectNear(glm::normalize(r.direction), c.forward(), 1e-6);  // float matrices
        // From the near plane to the far plane.
        expectNear(r.origin, glm::dvec3(c.eye()) + double(c.nearPlane()) * c.forward(), 1e-5);
        EXPECT_NEAR(glm::length(r.direction), c.farPlane() - c.nearPlane(), 1e-3);
    }
}

TEST(Camera, EveryPointOfAViewRayProjectsToItsPixel) {
    for (const Camera& c : someCameras()) {
        const glm::dvec2 pixel{kViewport.x + 17.0, kViewport.y + 401.0};
        const Ray r = c.viewRay(pixel, kViewport);
        for (double t : {0.0, 0.01, 0.3, 1.0}) {
            const Projection p = c.project(r.origin + t * r.direction, kViewport);
            ASSERT_TRUE(p.inFront);
            EXPECT_NEAR(p.pixel.x, pixel.x, 1e-6);
            EXPECT_NEAR(p.pixel.y, pixel.y, 1e-6);
        }
        // A pixel right of the centre looks to the right of the forward axis, one below it
        // below (y down).
        const Ray right = c.viewRay(
            {kViewport.x + kViewport.width, kViewport.y + kViewport.height / 2}, kViewport);
        EXPECT_GT(glm::dot(right.direction, c.right()), 0.0);
        const Ray down = c.viewRay(
            {kViewport.x + kViewport.width / 2, kViewport.y + kViewport.height}, kViewport);
        EXPECT_LT(glm::dot(down.direction, c.up()), 0.0);
    }
}

TEST(Camera, TheViewAxesAreAnOrthonormalRightHandedFrame) {
    for (const Camera& c : someCameras()) {
        const glm::dvec3 f = c.forward(), r = c.right(), u = c.up();
        EXPECT_NEAR(glm::length(f), 1.0, 1e-12);
        EXPECT_NEAR(glm::length(r), 1.0, 1e-12);
        EXPECT_NEAR(glm::length(u), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(f, r), 0.0, 1e-6);
        EXPECT_NEAR(glm::dot(f, u), 0.0, 1e-6);
        EXPECT_NEAR(glm::dot(r, u), 0.0, 1e-6);
        expectNear(glm::cross(r, u), -f, 1e-6);  // the view looks down its -z
    }
    // The front camera sits on +z looking at the face: right is +x, up +y.
    const Camera front = Camera::preset(ViewPreset::Front);
    expectNear(front.forward(), {0, 0, -1}, 1e-7);
    expectNear(front.right(), {1, 0, 0}, 1e-7);
    expectNear(front.up(), {0, 1, 0}, 1e-7);
}

TEST(Camera, APixelOffsetMovesAPointAtThatDepthByThatManyPixels) {
    for (const Camera& c : someCameras()) {
        const glm::dvec3 p = glm::dvec3(c.target) + 0.2 * c.up() - 0.3 * c.forward();
        const double depth = c.viewDepth(p);
        const glm::dvec2 delta{37.0, -12.5};
        const glm::dvec3 moved = p + c.pixelOffsetAt(delta, depth, kViewport.height);
        EXPECT_NEAR(c.viewDepth(moved), depth, 1e-6);  // in the view plane
        // To the float precision of the GL matrices (1e-7 of 40 px).
        const Projection a = c.project(p, kViewport), b = c.project(moved, kViewport);
        EXPECT_NEAR(b.pixel.x - a.pixel.x, delta.x, 1e-4);
        EXPECT_NEAR(b.pixel.y - a.pixel.y, delta.y, 1e-4);
    }
}

TEST(Camera, APanDragMovesWhatIsAtTheTargetWithTheMouse) {
    for (Camera c : someCameras()) {
        const glm::dvec3 p(c.target);
        const Projection before = c.project(p, kViewport);
        const glm::dvec2 delta{-23.0, 41.0};
        c.panPixels(delta, kViewport.height);
        const Projection after = c.project(p, kViewport);
        EXPECT_NEAR(after.pixel.x - before.pixel.x, delta.x, 1e-3);
        EXPECT_NEAR(after.pixel.y - before.pixel.y, delta.y, 1e-3);
    }
}

TEST(Camera, APointBehindTheEyeIsNotInFront) {
    const Camera c = Camera::preset(ViewPreset::Front);
    EXPECT_FALSE(c.project(glm::dvec3(c.eye()) - c.forward(), kViewport).inFront);
    EXPECT_TRUE(c.project(glm::dvec3(c.eye()) + c.forward(), kViewport).inFront);
}

}  // namespace
}  // namespace articula::render
