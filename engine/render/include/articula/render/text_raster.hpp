#pragma once
// Anti-aliased text drawn into an Image on the CPU (stb_truetype), for labels on contact
// sheets and video frames. UTF-8 in; Cyrillic needs a font that has it (DejaVu Sans does).
#include <string>
#include <vector>

#include "articula/render/image.hpp"

namespace articula::render {

// $ARTICULA_FONT if set, else Debian's DejaVu Sans (package fonts-dejavu-core).
std::string defaultFontPath();

class TextRasterizer {
  public:
    // Throws std::runtime_error naming the font file when it cannot be read or parsed.
    explicit TextRasterizer(const std::string& fontPath = defaultFontPath());
    ~TextRasterizer();
    TextRasterizer(const TextRasterizer&) = delete;
    TextRasterizer& operator=(const TextRasterizer&) = delete;

    // Width in pixels of the text at the given pixel height (ill-formed UTF-8 counts as '?').
    int measure(const std::string& utf8, float pixelHeight) const;
    // Draws with the top of the line box at y, blending `rgb` by glyph coverage.
    void draw(Image& image, int x, int y, const std::string& utf8, float pixelHeight,
              const unsigned char rgb[3]) const;

  private:
    std::vector<unsigned char> font_;
    void* info_ = nullptr;  // stbtt_fontinfo
};

}  // namespace articula::render
