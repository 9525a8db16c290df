#include "articula/render/caption.hpp"

#include <algorithm>

namespace articula::render {
namespace {

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    return s;
}

const unsigned char kDim[3] = {200, 200, 200}, kAmber[3] = {255, 190, 60};

}  // namespace

CaptionPainter::CaptionPainter(std::string text, const std::string& fontPath)
    : text_(std::move(text)), font_(fontPath) {}

void CaptionPainter::layout(int width, int height, std::size_t offset, std::size_t length) {
    const float size = std::max(14.0f, height / 22.0f);
    const int y = height - int(size * 1.6f);
    bandTop_ = std::max(0, y - 6);
    width_ = width;
    height_ = height;
    const std::string& source = text_;
    std::size_t from = 0, to = source.size();
    const std::size_t window = 120;  // bytes each side (~60 Cyrillic letters)
    if (source.size() > 2 * window) {
        from = offset > window ? offset - window : 0;
        to = std::min(source.size(), offset + window);
        while (from > 0 && (source[from] & 0xC0) == 0x80) --from;  // whole code points
        while (to < source.size() && (source[to] & 0xC0) == 0x80) ++to;
    }
    const std::size_t hs = std::clamp(offset, from, to);
    const std::size_t he = std::clamp(offset + length, hs, to);
    const std::string before = oneLine(source.substr(from, hs - from));
    const std::string spoken = oneLine(source.substr(hs, he - hs));
    const std::string after = oneLine(source.substr(he, to - he));
    // Coverage is what the text leaves on black when drawn in white.
    Image dim(width, height - bandTop_), lit(width, height - bandTop_);
    const unsigned char white[3] = {255, 255, 255};
    const int total = font_.measure(before + spoken + after, size);
    int x = std::max(8, (width - total) / 2);
    font_.draw(dim, x, y - bandTop_, before, size, white);
    x += font_.measure(before, size);
    font_.draw(lit, x, y - bandTop_, spoken, size, white);
    x += font_.measure(spoken, size);
    font_.draw(dim, x, y - bandTop_, after, size, white);
    const std::size_t n = std::size_t(width) * (height - bandTop_);
    dim_.resize(n);
    lit_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        dim_[k] = dim.rgb[3 * k];
        lit_[k] = lit.rgb[3 * k];
    }
}

void CaptionPainter::draw(Image& frame, std::size_t offset, std::size_t length) {
    const std::string key = std::to_string(frame.width) + "x" + std::to_string(frame.height) + "/" +
                            std::to_string(offset) + "/" + std::to_string(length);
    if (key != key_) {
        layout(frame.width, frame.height, offset, length);
        key_ = key;
    }
    std::size_t k = 0;
    for (int y = bandTop_; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x, ++k) {
            std::uint8_t* p = frame.pixel(x, y);
            const int a = dim_[k], b = lit_[k];
            for (int c = 0; c < 3; ++c) {
                int v = p[c] / 3;
                v = (v * (255 - a) + kDim[c] * a) / 255;
                p[c] = std::uint8_t((v * (255 - b) + kAmber[c] * b) / 255);
            }
        }
}

}  // namespace articula::render
