// The orbit camera's depth arithmetic, against its own projection matrix.
#include "articula/render/camera.hpp"

#include <gtest/gtest.h>

#include <glm/vec4.hpp>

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

}  // namespace
}  // namespace articula::render
