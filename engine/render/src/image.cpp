#include "articula/render/image.hpp"

#include <stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "articula/io/atomic_file.hpp"

namespace articula::render {

void Image::blit(const Image& src, int x, int y) {
    for (int sy = 0; sy < src.height; ++sy) {
        const int ty = y + sy;
        if (ty < 0 || ty >= height) continue;
        const int x0 = std::max(0, -x), x1 = std::min(src.width, width - x);
        if (x1 <= x0) continue;
        std::memcpy(pixel(x + x0, ty), src.pixel(x0, sy), std::size_t(x1 - x0) * 3);
    }
}

std::vector<std::uint8_t> encodePng(const Image& image) {
    std::vector<std::uint8_t> bytes;
    auto sink = [](void* ctx, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(ctx);
        const auto* p = static_cast<const std::uint8_t*>(data);
        out->insert(out->end(), p, p + size);
    };
    if (!stbi_write_png_to_func(sink, &bytes, image.width, image.height, 3, image.rgb.data(),
                                image.width * 3))
        throw std::runtime_error("PNG encoding failed");
    return bytes;
}

void writePng(const std::string& path, const Image& image) {
    const auto bytes = encodePng(image);
    writeFileAtomically(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace articula::render
