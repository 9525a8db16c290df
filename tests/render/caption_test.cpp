// The caption drawn into frames of every small size (CPU only, no GL): every write stays in
// the image. `render "ма" --size 64x20` once wrote the band above row 0 (heap corruption);
// the ASan build in ./test turns any such write into a failure.
#include "articula/render/caption.hpp"

#include <gtest/gtest.h>

#include <string>

namespace articula::render {
namespace {

TEST(Caption, EverySmallSizeStaysInsideTheImage) {
    CaptionPainter caption("ма мама, привет! Съешь же ещё этих мягких французских булок");
    for (int h = 1; h <= 48; ++h)
        for (int w : {1, 2, 7, 8, 15, 16, 17, 31, 64, 65}) {
            Image frame(w, h, 90);
            caption.draw(frame, 0, 2);
            caption.draw(frame, 9, 6);
            ASSERT_EQ(frame.rgb.size(), std::size_t(w) * h * 3) << w << "x" << h;
        }
}

TEST(Caption, TheReportedCaseDrawsTheBandOnTheFrame) {
    // 64x20: the band covers the whole frame (it is shorter than the band), text in amber.
    CaptionPainter caption("ма");
    Image frame(64, 20, 255);
    caption.draw(frame, 0, 2);
    ASSERT_EQ(frame.rgb.size(), 64u * 20 * 3);
    int darkened = 0, amber = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const std::uint8_t* p = frame.pixel(x, y);
            darkened += p[0] <= 85 && p[1] <= 85 && p[2] <= 85;
            amber += p[0] > 200 && p[1] > 120 && p[2] < 120;
        }
    EXPECT_GT(darkened, 64 * 20 / 2);
    EXPECT_GT(amber, 0);
}

}  // namespace
}  // namespace articula::render
