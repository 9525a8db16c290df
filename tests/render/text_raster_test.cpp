// Fonts that are not fonts: $ARTICULA_FONT=/etc/passwd, a truncated TrueType file or
// /dev/zero once crashed stb_truetype or were read without limit. Each is refused with a
// warning naming the file and what is wrong, and the default font (DejaVu Sans) draws.
#include "articula/render/text_raster.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace articula::render {
namespace {

const std::string kDejaVu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

std::vector<char> dejaVuBytes() {
    std::ifstream in(kDejaVu, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string writeTemp(const std::string& name, const std::vector<char>& bytes) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("articula_font_" + std::to_string(getpid()) + "_" + name);
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    return path.string();
}

// Builds the rasterizer from a bad font; expects the fallback to draw and a warning
// naming the file and containing `reason`.
void expectFallback(const std::string& path, const std::string& reason) {
    struct RemoveTemp {
        std::string path;
        ~RemoveTemp() {
            if (path.find("articula_font_") != std::string::npos) std::filesystem::remove(path);
        }
    } removeTemp{path};
    testing::internal::CaptureStderr();
    TextRasterizer text(path);
    const std::string warning = testing::internal::GetCapturedStderr();
    EXPECT_NE(warning.find(path), std::string::npos) << warning;
    EXPECT_NE(warning.find(reason), std::string::npos) << warning;
    EXPECT_GT(text.measure("мама", 20), 20);
    Image image(64, 24);
    const unsigned char white[3] = {255, 255, 255};
    text.draw(image, 2, 0, "ма", 20, white);
    int lit = 0;
    for (std::uint8_t v : image.rgb) lit += v > 128;
    EXPECT_GT(lit, 0);
}

TEST(TextRaster, TheDefaultFontLoadsWithoutAWarning) {
    testing::internal::CaptureStderr();
    TextRasterizer text(kDejaVu);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_GT(text.measure("мама", 20), 20);
}

TEST(TextRaster, ATextFileFallsBack) {
    expectFallback(writeTemp("passwd", {'r', 'o', 'o', 't', ':', 'x', ':', '0', ':', '0', ':',
                                        'r', 'o', 'o', 't', ':', '/', 'r', 'o', 'o', 't', '\n'}),
                   "not a TrueType font");
}

TEST(TextRaster, TruncatedTrueTypeFilesFallBack) {
    const std::vector<char> font = dejaVuBytes();
    ASSERT_GT(font.size(), 100000u);
    for (std::size_t keep : {4u, 12u, 40u, 300u, 5000u, 100000u}) {
        SCOPED_TRACE(keep);
        const std::vector<char> head(font.begin(), font.begin() + std::ptrdiff_t(keep));
        expectFallback(writeTemp("cut" + std::to_string(keep), head),
                       keep < 12 ? "not a TrueType font" : "truncated");
    }
}

TEST(TextRaster, ACorruptTableDirectoryFallsBack) {
    std::vector<char> font = dejaVuBytes();
    // The first table record's offset (bytes 12+8..12+11) points far past the end.
    font[20] = char(0x7F);
    expectFallback(writeTemp("corrupt", font), "does not fit");
}

// The table record {offset, length} of `tag` in a TrueType file.
std::size_t tableOffset(const std::vector<char>& font, const char* tag) {
    auto u16 = [&](std::size_t at) {
        return (std::size_t(std::uint8_t(font[at])) << 8) | std::uint8_t(font[at + 1]);
    };
    for (std::size_t t = 0; t < u16(4); ++t)
        if (std::equal(tag, tag + 4, font.begin() + std::ptrdiff_t(12 + 16 * t)))
            return (u16(12 + 16 * t + 8) << 16) | u16(12 + 16 * t + 10);
    return 0;
}

TEST(TextRaster, AGlyphOutsideTheOutlinesFallsBack) {
    std::vector<char> font = dejaVuBytes();
    const std::size_t loca = tableOffset(font, "loca");
    ASSERT_GT(loca, 0u);
    // Glyph 1's location (long or short offsets: the high bytes either way) far past 'glyf'.
    font[loca + 4] = char(0x7F);
    font[loca + 5] = char(0x7F);
    expectFallback(writeTemp("loca", font), "lies past the 'glyf' table");
}

TEST(TextRaster, DevicesAndDirectoriesAreNotRead) {
    expectFallback("/dev/zero", "not a regular file");
    expectFallback(std::filesystem::temp_directory_path().string(), "not a regular file");
    expectFallback("/nonexistent/font.ttf", "cannot open");
}

TEST(TextRaster, AFontOverTheSizeCapIsNotRead) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("articula_font_" + std::to_string(getpid()) + "_huge.ttf");
    { std::ofstream(path, std::ios::binary); }
    std::filesystem::resize_file(path, (32u << 20) + 1);  // sparse: no disk used
    expectFallback(path.string(), "larger than 32 MiB");
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace articula::render
