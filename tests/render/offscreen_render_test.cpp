// Real images from the headless renderer, looked at pixel by pixel. Runs with no X server:
// DISPLAY is removed before the context is made.
#include <gtest/gtest.h>

#include <cstdlib>

#include "articula/render/offscreen_renderer.hpp"

namespace articula::render {
namespace {

struct Box {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, count = 0;
};

bool isBackground(const std::uint8_t* p, const glm::vec3& bg) {
    return std::abs(p[0] - bg.r * 255) < 6 && std::abs(p[1] - bg.g * 255) < 6 &&
           std::abs(p[2] - bg.b * 255) < 6;
}

Box foreground(const Image& im, const glm::vec3& bg) {
    Box b;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            if (!isBackground(im.pixel(x, y), bg)) {
                b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
                b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
                ++b.count;
            }
    return b;
}

class OffscreenRender : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { unsetenv("DISPLAY"); }
};

TEST_F(OffscreenRender, FrontViewIsAFramedSkinColouredHead) {
    const HeadModel head = makeDefaultHead();
    OffscreenRenderer r(head, 320, 320, 160, 120);
    const DrawOptions o;
    const Image im = r.render(toCartesian(head.rest), Camera::preset(ViewPreset::Front), o);
    ASSERT_EQ(im.width, 320);
    const Box b = foreground(im, o.background);
    EXPECT_GT(b.count, 320 * 320 / 4) << "the head fills a good part of the frame";
    EXPECT_GT(b.y0, 3) << "the crown is inside the frame";
    EXPECT_NEAR((b.x0 + b.x1) / 2.0, 160.0, 8.0) << "the head is centred";
    EXPECT_GT(b.x0, 10);
    EXPECT_LT(b.x1, 310);
    // Mid-forehead is lit skin: red > green > blue.
    const std::uint8_t* skin = im.pixel(160, b.y0 + (b.y1 - b.y0) / 5);
    EXPECT_GT(skin[0], skin[1]);
    EXPECT_GT(skin[1], skin[2]);
    EXPECT_GT(skin[0], 120);
    // The lips, below the centre, are redder than the forehead.
    int reddest = 0;
    for (int y = 160; y < 250; ++y) {
        const std::uint8_t* p = im.pixel(160, y);
        reddest = std::max(reddest, p[0] - p[1]);
    }
    EXPECT_GT(reddest, skin[0] - skin[1] + 25);
}

TEST_F(OffscreenRender, ViewsAndWireframeChangeTheImage) {
    const HeadModel head = makeDefaultHead();
    OffscreenRenderer r(head, 200, 200, 80, 60);
    const auto net = toCartesian(head.rest);
    const Image front = r.render(net, Camera::preset(ViewPreset::Front));
    const Image side = r.render(net, Camera::preset(ViewPreset::Side));
    DrawOptions wire;
    wire.controlNet = true;
    const Image wired = r.render(net, Camera::preset(ViewPreset::Front), wire);
    auto differing = [](const Image& a, const Image& b) {
        int n = 0;
        for (std::size_t k = 0; k < a.rgb.size(); k += 3)
            n += std::abs(a.rgb[k] - b.rgb[k]) + std::abs(a.rgb[k + 1] - b.rgb[k + 1]) > 30;
        return n;
    };
    EXPECT_GT(differing(front, side), 2000);
    EXPECT_GT(differing(front, wired), 500);
    // The side view (camera on +x looking at -x, the face on the image's left) is a profile
    // about as wide as the front view.
    const Box b = foreground(side, DrawOptions{}.background);
    const Box f = foreground(front, DrawOptions{}.background);
    EXPECT_LT(b.x1 - b.x0, f.x1 - f.x0 + 60);
}

TEST_F(OffscreenRender, LookingUpTheNeckShowsTheInsideNotAHole) {
    // From below, the open neck shows the inside of the head: back faces must be drawn there
    // (the renderer culls them only where the inside cannot show).
    const HeadModel head = makeDefaultHead();
    OffscreenRenderer r(head, 160, 160, 80, 60);
    const auto net = toCartesian(head.rest);
    double neckY = 1e9;
    for (int i = 0; i < head.spec.nu; ++i) neckY = std::min(neckY, net[i].y);
    Camera below;
    below.target = glm::vec3(0.0f, float(neckY), 0.0f);
    below.pitch = -1.45f;  // from under the neck, looking up
    below.distance = 3.0f;
    const DrawOptions o;
    const Image im = r.render(net, below, o);
    int background = 0;
    for (int y = 70; y < 90; ++y)
        for (int x = 70; x < 90; ++x) background += isBackground(im.pixel(x, y), o.background);
    EXPECT_EQ(background, 0) << "the neck's opening shows the background through the head";
}

TEST_F(OffscreenRender, PngEncodesTheImage) {
    Image im(4, 3, 200);
    const auto png = encodePng(im);
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png[1], 'P');
    EXPECT_EQ(png[2], 'N');
    EXPECT_EQ(png[3], 'G');
}

}  // namespace
}  // namespace articula::render
