#pragma once
// An 8-bit RGB image, rows top to bottom, and PNG output.
#include <cstdint>
#include <string>
#include <vector>

namespace articula::render {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // width*height*3, row 0 at the top

    Image() = default;
    Image(int w, int h, std::uint8_t fill = 0)
        : width(w), height(h), rgb(std::size_t(w) * h * 3, fill) {}
    std::uint8_t* pixel(int x, int y) { return &rgb[(std::size_t(y) * width + x) * 3]; }
    const std::uint8_t* pixel(int x, int y) const { return &rgb[(std::size_t(y) * width + x) * 3]; }
    // Copies src with its top-left corner at (x, y), clipped.
    void blit(const Image& src, int x, int y);
};

// PNG bytes of an image (stb_image_write).
std::vector<std::uint8_t> encodePng(const Image& image);
// Writes a PNG atomically; throws std::runtime_error naming the path.
void writePng(const std::string& path, const Image& image);

}  // namespace articula::render
