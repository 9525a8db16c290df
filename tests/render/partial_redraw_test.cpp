// The editor's viewport during playback redraws only where the face moved
// (HeadScene::changedSinceShown, drawn again under a scissor box). Frame after frame of a
// spoken phrase, that image must stay the one a whole redraw makes, while drawing far fewer
// pixels.
#include <gtest/gtest.h>

#include <cstdlib>

#include "articula/head/muscle_field.hpp"
#include "articula/library/library_io.hpp"
#include "articula/render/framebuffer.hpp"
#include "articula/render/gl.hpp"
#include "articula/render/head_scene.hpp"
#include "articula/render/offscreen_context.hpp"
#include "articula/render/video_render.hpp"
#include "articula/speech/pipeline.hpp"
#include "image_difference.hpp"

namespace articula::render {
namespace {

constexpr int kWidth = 634, kHeight = 351;  // the default window's viewport canvas

class PartialRedraw : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { unsetenv("DISPLAY"); }
};

// Draws only `box` (all of it when null) of the scene into fb, as the editor's window does.
void drawInto(Framebuffer& fb, HeadScene& scene, const Camera& camera, const PixelBox* box) {
    fb.bind();
    DrawOptions o;
    o.markers = false;
    glEnable(GL_SCISSOR_TEST);
    if (box)
        glScissor(box->x0, box->y0, box->x1 - box->x0, box->y1 - box->y0);
    else
        glScissor(0, 0, kWidth, kHeight);
    scene.draw(camera, kWidth, kHeight, o);
    glDisable(GL_SCISSOR_TEST);
}

TEST_F(PartialRedraw, RedrawingWhereTheFaceMovedDrawsWhatAWholeRedrawDraws) {
    const LoadResult r = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
    ASSERT_TRUE(r.ok()) << r.formatted();
    const PoseLibrary& lib = *r.library;
    const auto context = OffscreenContext::create();
    context->makeCurrent();
    const Camera camera = videoCamera(ViewPreset::Front);
    const Speech speech = speak("Мама мыла раму", lib);
    const PoseField field(lib);
    HeadScene scene(lib.head, 82, 61), reference(lib.head, 82, 61);
    Framebuffer window(kWidth, kHeight, 0), whole(kWidth, kHeight, 0);

    scene.setNet(field.net(speech.timeline.stateAt(0.0)));
    drawInto(window, scene, camera, nullptr);
    scene.markShown();
    double drawnShare = 0;
    int frames = 0, worst = 0;
    for (double t = 1.0 / 30; t < speech.timeline.duration(); t += 1.0 / 30, ++frames) {
        const std::vector<glm::dvec3> net = field.net(speech.timeline.stateAt(t));
        scene.setNet(net);
        if (const std::optional<PixelBox> box = scene.changedSinceShown(camera, kWidth, kHeight)) {
            drawInto(window, scene, camera, &*box);
            drawnShare += double(box->x1 - box->x0) * (box->y1 - box->y0) / (kWidth * kHeight);
        }
        if (frames % 10 != 9) continue;  // compare every tenth frame with a whole redraw
        reference.setNet(net);
        drawInto(whole, reference, camera, nullptr);
        const test::Difference d = test::compare(window.read(), whole.read());
        EXPECT_LT(d.mean, 0.05) << "at " << t << " s";
        EXPECT_LT(d.share, 0.0005) << "at " << t << " s";
        worst = std::max(worst, int(d.share * kWidth * kHeight));
    }
    drawnShare /= frames;
    std::printf("%d frames: %.1f%% of the viewport redrawn on average; at most %d pixels off\n",
                frames, 100 * drawnShare, worst);
    EXPECT_LT(drawnShare, 0.4) << "the point: most of the viewport is not drawn again";
    EXPECT_GT(drawnShare, 0.01) << "the mouth moves";
}

TEST_F(PartialRedraw, AFaceStandingStillNeedsNothingAndANewSamplingNeedsAll) {
    const HeadModel head = makeDefaultHead();
    const auto context = OffscreenContext::create();
    context->makeCurrent();
    const Camera camera = videoCamera(ViewPreset::Front);
    HeadScene scene(head, 40, 30);
    const std::vector<glm::dvec3> rest = toCartesian(head.rest);
    scene.setNet(rest);
    EXPECT_EQ(scene.changedSinceShown(camera, kWidth, kHeight), (PixelBox{0, 0, kWidth, kHeight}))
        << "nothing drawn yet";
    EXPECT_EQ(scene.changedSinceShown(camera, kWidth, kHeight), std::nullopt);
    scene.setNet(rest);
    EXPECT_EQ(scene.changedSinceShown(camera, kWidth, kHeight), std::nullopt) << "the same net";
    scene.setSampling(41, 30);
    EXPECT_EQ(scene.changedSinceShown(camera, kWidth, kHeight), (PixelBox{0, 0, kWidth, kHeight}));
}

}  // namespace
}  // namespace articula::render
