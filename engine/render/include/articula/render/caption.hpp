#pragma once
// The subtitle of a spoken phrase along the bottom of a video frame, the sound being spoken
// in amber: what lip-sync review needs. Long texts show a window around the current sound.
// The line is laid out and rasterized once per sound (not per frame) and blended in.
#include <cstddef>
#include <string>
#include <vector>

#include "articula/render/image.hpp"
#include "articula/render/text_raster.hpp"

namespace articula::render {

class CaptionPainter {
  public:
    // Throws std::runtime_error naming the font when it cannot be read.
    explicit CaptionPainter(std::string text, const std::string& fontPath = defaultFontPath());

    // Darkens the bottom band of the frame and draws the text, bytes [offset, offset+length)
    // highlighted.
    void draw(Image& frame, std::size_t offset, std::size_t length);

  private:
    void layout(int width, int height, std::size_t offset, std::size_t length);
    std::string text_;
    TextRasterizer font_;
    // The last line drawn: coverage of the dim and the highlighted text over the band.
    std::string key_;
    int bandTop_ = 0, width_ = 0, height_ = 0;
    std::vector<std::uint8_t> dim_, lit_;  // width x (height - bandTop_)
};

}  // namespace articula::render
