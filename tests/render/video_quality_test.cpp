// The phrase video's cheaper settings against a high-quality reference, pixel by pixel: the
// tessellation chosen from the face's size on screen must draw what the old fixed 320x240
// sampling drew, for the open-mouthed and the rest face of the Russian library.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "articula/head/muscle_field.hpp"
#include "articula/library/library_io.hpp"
#include "articula/render/offscreen_renderer.hpp"
#include "articula/render/video_render.hpp"
#include "image_difference.hpp"

namespace articula::render {
namespace {

using test::compare;
using test::Difference;

class VideoQuality : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { unsetenv("DISPLAY"); }
    static PoseLibrary library() {
        const LoadResult r = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
        EXPECT_TRUE(r.ok()) << r.formatted();
        return *r.library;
    }
};

Image renderAt(const HeadModel& head, const std::vector<glm::dvec3>& net, Sampling s,
               int multisamples) {
    OffscreenRenderer r(head, 640, 480, s.su, s.sv, multisamples);
    return r.render(net, videoCamera(ViewPreset::Front));
}

// The bound: a mean of 0.5 levels is half of the smallest step an 8-bit image can show, and
// H.264 at its default quality moves pixels by more than that (yuv420p alone halves the
// chroma resolution). Fewer than 0.2% of the pixels (~600 of 307,200: a thin line along a
// silhouette) may be far off; a visibly different face is far above both, as the last check
// shows.
constexpr double kMaxMeanLevels = 0.5, kMaxFarShare = 0.002;

TEST_F(VideoQuality, ScreenSizedTessellationDrawsWhatTheFineOneDrew) {
    const PoseLibrary lib = library();
    const Camera camera = videoCamera(ViewPreset::Front);
    for (const char* key : {"а", "rest"}) {
        const Pose* pose = lib.findPose(key);
        ASSERT_NE(pose, nullptr) << key;
        const std::vector<glm::dvec3> net = deformedNet(lib, *pose);
        const Sampling chosen = samplingForScreen(lib.head.spec, net, camera, 640, 480,
                                                  {kDefaultSamplesU, kDefaultSamplesV});
        EXPECT_LT(chosen.su * chosen.sv, kDefaultSamplesU * kDefaultSamplesV / 2)
            << "at 640x480 the face needs far fewer samples than 320x240";
        const Image reference = renderAt(lib.head, net, {kDefaultSamplesU, kDefaultSamplesV}, 4);
        const Image image = renderAt(lib.head, net, chosen, 4);
        const Difference d = compare(image, reference);
        std::printf("pose %s: %dx%d samples: mean %.3f levels, %.4f%% far off\n", key, chosen.su,
                    chosen.sv, d.mean, 100 * d.share);
        EXPECT_LT(d.mean, kMaxMeanLevels) << key;
        EXPECT_LT(d.share, kMaxFarShare) << key;
    }
    // The measure sees a real loss: the net's own resolution (one sample per span) fails.
    const std::vector<glm::dvec3> open = deformedNet(lib, *lib.findPose("а"));
    const Image reference = renderAt(lib.head, open, {kDefaultSamplesU, kDefaultSamplesV}, 4);
    const Difference coarse =
        compare(renderAt(lib.head, open, {lib.head.spec.nu, lib.head.spec.nv}, 4), reference);
    std::printf("one sample per span: mean %.3f levels, %.4f%% far off\n", coarse.mean,
                100 * coarse.share);
    EXPECT_TRUE(coarse.mean > kMaxMeanLevels || coarse.share > kMaxFarShare);
}

TEST_F(VideoQuality, SamplingFollowsTheFaceSizeOnScreen) {
    const PoseLibrary lib = library();
    const std::vector<glm::dvec3> net = toCartesian(lib.head.rest);
    const Camera camera = videoCamera(ViewPreset::Front);
    const Sampling finest{kDefaultSamplesU, kDefaultSamplesV};
    const Sampling small = samplingForScreen(lib.head.spec, net, camera, 160, 120, finest);
    const Sampling medium = samplingForScreen(lib.head.spec, net, camera, 640, 480, finest);
    const Sampling large = samplingForScreen(lib.head.spec, net, camera, 2560, 1920, finest);
    EXPECT_LT(small.sv, medium.sv);
    EXPECT_LE(medium.sv, large.sv);
    EXPECT_EQ(large, finest) << "never finer than the finest";
    EXPECT_GE(small.su, 3 * lib.head.spec.nu) << "at least 3 samples a span";
    EXPECT_GE(small.sv, 3 * lib.head.spec.nv);
    // The u:v proportion of the finest sampling is kept.
    EXPECT_NEAR(double(medium.su) / medium.sv, 320.0 / 240.0, 0.05);
}

}  // namespace
}  // namespace articula::render
