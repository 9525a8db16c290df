#include "articula/render/text_raster.hpp"

#include <stb_truetype.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "articula/io/utf8.hpp"

namespace articula::render {
namespace {

std::vector<char32_t> codePoints(const std::string& utf8) {
    std::vector<char32_t> out;
    for (const CodePoint& c : decodeUtf8(utf8, Utf8Mode::Lenient).codePoints)
        out.push_back(c.value == kReplacementCharacter ? U'?' : c.value);
    return out;
}

}  // namespace

std::string defaultFontPath() {
    if (const char* f = std::getenv("ARTICULA_FONT"); f && *f) return f;
    return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

TextRasterizer::TextRasterizer(const std::string& fontPath) {
    std::ifstream in(fontPath, std::ios::binary);
    if (!in)
        throw std::runtime_error(fontPath +
                                 ": cannot read the label font (install fonts-dejavu-core "
                                 "or set ARTICULA_FONT)");
    font_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    auto* info = new stbtt_fontinfo;
    if (font_.empty() ||
        !stbtt_InitFont(info, font_.data(), stbtt_GetFontOffsetForIndex(font_.data(), 0))) {
        delete info;
        throw std::runtime_error(fontPath + ": not a TrueType font");
    }
    info_ = info;
}

TextRasterizer::~TextRasterizer() {
    delete static_cast<stbtt_fontinfo*>(info_);
}

int TextRasterizer::measure(const std::string& utf8, float pixelHeight) const {
    const auto* info = static_cast<const stbtt_fontinfo*>(info_);
    const float scale = stbtt_ScaleForPixelHeight(info, pixelHeight);
    float width = 0;
    const auto cps = codePoints(utf8);
    for (std::size_t k = 0; k < cps.size(); ++k) {
        int advance = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(info, int(cps[k]), &advance, &lsb);
        width += advance * scale;
        if (k + 1 < cps.size())
            width += scale * stbtt_GetCodepointKernAdvance(info, int(cps[k]), int(cps[k + 1]));
    }
    return int(std::ceil(width));
}

void TextRasterizer::draw(Image& image, int x, int y, const std::string& utf8, float pixelHeight,
                          const unsigned char rgb[3]) const {
    const auto* info = static_cast<const stbtt_fontinfo*>(info_);
    const float scale = stbtt_ScaleForPixelHeight(info, pixelHeight);
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(info, &ascent, &descent, &gap);
    const int baseline = y + int(std::round(ascent * scale));
    float pen = float(x);
    const auto cps = codePoints(utf8);
    for (std::size_t k = 0; k < cps.size(); ++k) {
        int w = 0, h = 0, xoff = 0, yoff = 0;
        unsigned char* bitmap =
            stbtt_GetCodepointBitmap(info, scale, scale, int(cps[k]), &w, &h, &xoff, &yoff);
        const int gx = int(std::round(pen)) + xoff, gy = baseline + yoff;
        for (int by = 0; by < h; ++by)
            for (int bx = 0; bx < w; ++bx) {
                const int px = gx + bx, py = gy + by;
                if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
                const int a = bitmap[by * w + bx];
                std::uint8_t* p = image.pixel(px, py);
                for (int c = 0; c < 3; ++c)
                    p[c] = std::uint8_t((p[c] * (255 - a) + rgb[c] * a) / 255);
            }
        stbtt_FreeBitmap(bitmap, nullptr);
        int advance = 0, lsb = 0;
        stbtt_GetCodepointHMetrics(info, int(cps[k]), &advance, &lsb);
        pen += advance * scale;
        if (k + 1 < cps.size())
            pen += scale * stbtt_GetCodepointKernAdvance(info, int(cps[k]), int(cps[k + 1]));
    }
}

}  // namespace articula::render
