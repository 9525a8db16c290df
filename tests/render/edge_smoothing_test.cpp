// FXAA on the CPU (render/edge_smoothing.hpp): flat areas and soft gradients are left alone; a
// staircase edge becomes a ramp; and on a real render of the head, the aliased frame comes out
// closer to the 4x multisampled one than it went in.
#include "articula/render/edge_smoothing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>

#include "articula/render/offscreen_renderer.hpp"

namespace articula::render {
namespace {

Image grey(int w, int h, std::uint8_t v) {
    return Image(w, h, v);
}

// The mean difference from `reference` over the channels where `aliased` is off by more than
// 8 levels: the edges (inside, shading differs by a level or so either way).
double edgeDifference(const Image& image, const Image& aliased, const Image& reference) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < reference.rgb.size(); ++k)
        if (std::abs(int(aliased.rgb[k]) - int(reference.rgb[k])) > 8) {
            sum += std::abs(int(image.rgb[k]) - int(reference.rgb[k]));
            ++n;
        }
    return n ? sum / n : 0.0;
}

TEST(EdgeSmoothing, FlatAndSoftImagesAreLeftAlone) {
    const Image flat = grey(16, 12, 90);
    EXPECT_EQ(smoothEdges(flat).rgb, flat.rgb);
    Image ramp(32, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 32; ++x)
            for (int c = 0; c < 3; ++c) ramp.pixel(x, y)[c] = std::uint8_t(60 + 2 * x);
    EXPECT_EQ(smoothEdges(ramp).rgb, ramp.rgb) << "a gentle gradient is no edge";
    const Image tiny = grey(2, 2, 0);
    EXPECT_EQ(smoothEdges(tiny).rgb, tiny.rgb);
}

TEST(EdgeSmoothing, AStaircaseBecomesARamp) {
    // A dark shape whose upper edge climbs one pixel every 8 columns: aliased, two levels only.
    Image stairs(64, 16, 230);
    for (int x = 0; x < 64; ++x)
        for (int y = 8 - x / 8 + 4; y < 16; ++y)
            for (int c = 0; c < 3; ++c) stairs.pixel(x, y)[c] = 20;
    const Image smooth = smoothEdges(stairs);
    int between = 0, farChanged = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 64; ++x) {
            const int v = smooth.pixel(x, y)[0];
            if (v > 25 && v < 225) ++between;
            const int edgeRow = 8 - x / 8 + 4;
            if (std::abs(y - edgeRow) > 2 && v != stairs.pixel(x, y)[0]) ++farChanged;
        }
    EXPECT_GT(between, 30) << "intermediate levels along the steps";
    EXPECT_EQ(farChanged, 0) << "pixels away from the edge are untouched";
}

TEST(EdgeSmoothing, ThePictureBorderIsSmoothedAsIfItsPixelsWentOn) {
    // Shapes with aliased edges right up to the border: smoothing the picture alone must give
    // what smoothing it grown by copies of its border pixels gives inside (the border's
    // neighbours and the walks along its edges read the nearest pixel), whichever way each
    // pixel's reads are done.
    const int w = 61, h = 47, pad = 14;
    Image image(w, h, 200);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool disc = (x - 5) * (x - 5) + (y - 40) * (y - 40) < 300;
            const bool band = (x + 2 * y) % 37 < 9;
            const bool stripe = x * 7 / 5 % 23 == y % 23;
            auto* p = image.pixel(x, y);
            if (disc || band || stripe) {
                p[0] = std::uint8_t(20 + 3 * x);
                p[1] = std::uint8_t(40 + 2 * y);
                p[2] = 30;
            }
        }
    Image grown(w + 2 * pad, h + 2 * pad);
    for (int y = 0; y < grown.height; ++y)
        for (int x = 0; x < grown.width; ++x) {
            const auto* src =
                image.pixel(std::clamp(x - pad, 0, w - 1), std::clamp(y - pad, 0, h - 1));
            std::copy(src, src + 3, grown.pixel(x, y));
        }
    const Image smooth = smoothEdges(image), smoothGrown = smoothEdges(grown);
    int changed = 0, differ = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                changed += smooth.pixel(x, y)[c] != image.pixel(x, y)[c];
                differ += smooth.pixel(x, y)[c] != smoothGrown.pixel(x + pad, y + pad)[c];
            }
    EXPECT_GT(changed, 300) << "the edges were smoothed";
    EXPECT_EQ(differ, 0);
}

TEST(EdgeSmoothing, AVideoSmoothedWhereItChangedIsSmoothedAsEachFrameAlone) {
    // A still striped background with a dark staircase disc moving over it, one or two pixels
    // a frame, to the picture's border and out; a frame like the last; a new size.
    const auto frame = [](int w, int h, int cx, int cy) {
        Image f(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                auto* p = f.pixel(x, y);
                const bool stripe = (x * 3 + y * 5) % 29 < 11;
                const bool disc = (x - cx) * (x - cx) + (y - cy) * (y - cy) < 120;
                p[0] = disc ? 25 : stripe ? 210 : 120;
                p[1] = disc ? 30 : stripe ? 190 : std::uint8_t(100 + x);
                p[2] = disc ? 35 : 90;
            }
        return f;
    };
    EdgeSmoother smoother;
    int changedPixels = 0;
    const std::vector<std::array<int, 4>> video = {
        {90, 60, 40, 30}, {90, 60, 41, 30}, {90, 60, 43, 31}, {90, 60, 43, 31}, {90, 60, 60, 40},
        {90, 60, 80, 50}, {90, 60, 88, 58}, {90, 60, 95, 66}, {70, 50, 30, 20}, {70, 50, 31, 21}};
    for (std::size_t k = 0; k < video.size(); ++k) {
        const auto [w, h, cx, cy] = video[k];
        const Image f = frame(w, h, cx, cy);
        const Image alone = smoothEdges(f);
        EXPECT_EQ(smoother.smooth(f).rgb, alone.rgb) << "frame " << k;
        for (std::size_t i = 0; i < f.rgb.size(); ++i) changedPixels += alone.rgb[i] != f.rgb[i];
    }
    EXPECT_GT(changedPixels, 1000) << "the edges were smoothed";
    // A long shallow staircase with a notch moving along it: pixels of the edge up to ten
    // away walk into the notch, so their results change too.
    EdgeSmoother along;
    for (int k = 0; k < 6; ++k) {
        Image f(120, 40, 230);
        for (int x = 0; x < 120; ++x)
            for (int y = 30 - x / 8; y < 40; ++y)
                for (int c = 0; c < 3; ++c) f.pixel(x, y)[c] = 20;
        const int nx = 50 + 3 * k, ny = 30 - nx / 8 - 1;
        for (int c = 0; c < 3; ++c) f.pixel(nx, ny)[c] = 20;
        EXPECT_EQ(along.smooth(f).rgb, smoothEdges(f).rgb) << "notch at " << nx;
    }
}

TEST(EdgeSmoothing, AnAliasedHeadComesCloserToItsMultisampledRender) {
    unsetenv("DISPLAY");
    const HeadModel head = makeDefaultHead();
    const auto net = toCartesian(head.rest);
    const Camera camera = Camera::preset(ViewPreset::ThreeQuarter);
    const Image reference = OffscreenRenderer(head, 320, 240, 160, 120, 4).render(net, camera);
    const Image aliased = OffscreenRenderer(head, 320, 240, 160, 120, 0).render(net, camera);
    const Image smoothed = smoothEdges(aliased);
    const double before = edgeDifference(aliased, aliased, reference),
                 after = edgeDifference(smoothed, aliased, reference);
    EXPECT_GT(before, 20.0);
    // Measured: 35.6 levels off before, 16.7 after.
    EXPECT_LT(after, 0.6 * before) << "before " << before << ", after " << after;
}

}  // namespace
}  // namespace articula::render
