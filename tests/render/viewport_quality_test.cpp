// The editor viewport's tessellation against a high-quality reference, pixel by pixel: the
// sampling chosen for the default window's viewport (samples 9 px apart, at least 2 a span,
// no multisampling, like the editor's window) must draw what 320x240 samples draw, for the
// open-mouthed and the rest face of the Russian library.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "articula/head/muscle_field.hpp"
#include "articula/library/library_io.hpp"
#include "articula/render/offscreen_renderer.hpp"
#include "articula/render/screen_sampling.hpp"
#include "articula/render/video_render.hpp"
#include "image_difference.hpp"

namespace articula::render {
namespace {

// The default window's viewport canvas (1280x720, default layout), in pixels.
constexpr int kWidth = 634, kHeight = 351;
// The editor's finest sampling (--tessellation's default).
constexpr Sampling kEditorFinest{160, 120};

using test::compare;
using test::Difference;

Image renderAt(const HeadModel& head, const std::vector<glm::dvec3>& net, Sampling s) {
    OffscreenRenderer r(head, kWidth, kHeight, s.su, s.sv, 0);
    return r.render(net, videoCamera(ViewPreset::Front));
}

// The same bounds as the video's (video_quality_test.cpp): half an 8-bit step on average, and
// fewer than 0.2% of the pixels far off (a thin line along a silhouette).
constexpr double kMaxMeanLevels = 0.5, kMaxFarShare = 0.002;

class ViewportQuality : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { unsetenv("DISPLAY"); }
};

TEST_F(ViewportQuality, ViewportTessellationDrawsWhatTheFineOneDrew) {
    const LoadResult r = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
    ASSERT_TRUE(r.ok()) << r.formatted();
    const PoseLibrary& lib = *r.library;
    const Camera camera = videoCamera(ViewPreset::Front);
    for (const char* key : {"а", "rest"}) {
        const Pose* pose = lib.findPose(key);
        ASSERT_NE(pose, nullptr) << key;
        const std::vector<glm::dvec3> net = deformedNet(lib, *pose);
        const Sampling chosen =
            samplingForScreen(lib.head.spec, net, camera, kWidth, kHeight, kEditorFinest,
                              kViewportPixelsPerSample, kViewportMinSamplesPerSpan);
        const Sampling before = samplingForScreen(lib.head.spec, net, camera, kWidth, kHeight,
                                                  kEditorFinest);  // 6 px, 3 a span
        EXPECT_LT(chosen.su * chosen.sv, before.su * before.sv * 2 / 3)
            << "far fewer triangles than 6 px and 3 samples a span";
        const Image reference = renderAt(lib.head, net, {kDefaultSamplesU, kDefaultSamplesV});
        const Difference d = compare(renderAt(lib.head, net, chosen), reference);
        const Difference old = compare(renderAt(lib.head, net, before), reference);
        std::printf(
            "pose %s: %dx%d samples: mean %.3f levels, %.4f%% far off (%dx%d: %.3f, "
            "%.4f%%)\n",
            key, chosen.su, chosen.sv, d.mean, 100 * d.share, before.su, before.sv, old.mean,
            100 * old.share);
        EXPECT_LT(d.mean, kMaxMeanLevels) << key;
        EXPECT_LT(d.share, kMaxFarShare) << key;
    }
    // The measure sees a real loss: one sample per span fails.
    const std::vector<glm::dvec3> open = deformedNet(lib, *lib.findPose("а"));
    const Image reference = renderAt(lib.head, open, {kDefaultSamplesU, kDefaultSamplesV});
    const Difference coarse =
        compare(renderAt(lib.head, open, {lib.head.spec.nu, lib.head.spec.nv}), reference);
    std::printf("one sample per span: mean %.3f levels, %.4f%% far off\n", coarse.mean,
                100 * coarse.share);
    EXPECT_TRUE(coarse.mean > kMaxMeanLevels || coarse.share > kMaxFarShare);
}

}  // namespace
}  // namespace articula::render
