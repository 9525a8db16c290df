#include "articula/render/texture_decode.hpp"

#include <stb_image.h>
#include <webp/decode.h>

#include <climits>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace articula::render {
namespace {

bool startsWith(std::span<const std::uint8_t> b, const char* magic, std::size_t at = 0) {
    const std::size_t n = std::strlen(magic);
    return b.size() >= at + n && std::memcmp(b.data() + at, magic, n) == 0;
}

std::string sniff(std::span<const std::uint8_t> b) {
    if (startsWith(b, "\x89PNG")) return "image/png";
    if (startsWith(b, "\xFF\xD8\xFF")) return "image/jpeg";
    if (startsWith(b, "RIFF") && startsWith(b, "WEBP", 8)) return "image/webp";
    return "";
}

void checkSize(int w, int h, const std::string& what) {
    if (w < 1 || h < 1 || w > kMaxTextureSide || h > kMaxTextureSide)
        throw std::runtime_error(what + ": image of " + std::to_string(w) + "x" +
                                 std::to_string(h) + " pixels (at most " +
                                 std::to_string(kMaxTextureSide) + " a side)");
}

}  // namespace

MeshTexture decodeTexture(std::span<const std::uint8_t> bytes, std::string_view mimeType,
                          const std::string& what) {
    const std::string type = mimeType.empty() ? sniff(bytes) : std::string(mimeType);
    if (bytes.empty()) throw std::runtime_error(what + ": the image has no bytes");
    if (bytes.size() > std::size_t(INT_MAX))
        throw std::runtime_error(what + ": the image is over 2 GB");
    MeshTexture t;
    if (type == "image/webp") {
        if (!WebPGetInfo(bytes.data(), bytes.size(), &t.width, &t.height))
            throw std::runtime_error(what + ": not a readable WebP image");
        checkSize(t.width, t.height, what);
        t.rgba.resize(std::size_t(t.width) * t.height * 4);
        if (!WebPDecodeRGBAInto(bytes.data(), bytes.size(), t.rgba.data(), t.rgba.size(),
                                t.width * 4))
            throw std::runtime_error(what + ": the WebP image is corrupt");
        return t;
    }
    if (type != "image/png" && type != "image/jpeg")
        throw std::runtime_error(what + ": images of type '" + type +
                                 "' are not read (PNG, JPEG and WebP are)");
    const int n = static_cast<int>(bytes.size());
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), n, &w, &h, &channels))
        throw std::runtime_error(what + ": not a readable " + type.substr(6) + " image (" +
                                 stbi_failure_reason() + ")");
    checkSize(w, h, what);
    std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> pixels(
        stbi_load_from_memory(bytes.data(), n, &w, &h, &channels, 4), stbi_image_free);
    if (!pixels)
        throw std::runtime_error(what + ": the " + type.substr(6) + " image is corrupt (" +
                                 stbi_failure_reason() + ")");
    t.width = w;
    t.height = h;
    t.rgba.assign(pixels.get(), pixels.get() + std::size_t(w) * h * 4);
    return t;
}

}  // namespace articula::render
