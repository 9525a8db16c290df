#include "articula/io/utf8.hpp"

#include <gtest/gtest.h>

#include "articula/io/case_fold.hpp"

namespace articula {
namespace {

std::string errorOf(std::string_view bytes) {
    try {
        decodeUtf8(bytes);
    } catch (const Utf8Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(Utf8, DecodesCodePointsWithByteOffsets) {
    const DecodedText d = decodeUtf8("aё€😀");
    ASSERT_EQ(d.codePoints.size(), 4u);
    const char32_t values[] = {U'a', U'ё', U'€', U'😀'};
    const std::size_t offsets[] = {0, 1, 3, 6}, lengths[] = {1, 2, 3, 4};
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(d.codePoints[k].value, values[k]);
        EXPECT_EQ(d.codePoints[k].offset, offsets[k]);
        EXPECT_EQ(d.codePoints[k].length, lengths[k]);
    }
    EXPECT_TRUE(d.replacements.empty());
}

TEST(Utf8, AcceptsTheEdgesOfEveryRange) {
    // U+0080, U+07FF, U+0800, U+D7FF, U+E000, U+FFFF, U+10000, U+10FFFF.
    const DecodedText d = decodeUtf8(
        "\xC2\x80\xDF\xBF\xE0\xA0\x80\xED\x9F\xBF\xEE\x80\x80\xEF\xBF\xBF\xF0\x90\x80\x80"
        "\xF4\x8F\xBF\xBF");
    const char32_t expected[] = {0x80, 0x7FF, 0x800, 0xD7FF, 0xE000, 0xFFFF, 0x10000, 0x10FFFF};
    ASSERT_EQ(d.codePoints.size(), 8u);
    for (int k = 0; k < 8; ++k) EXPECT_EQ(d.codePoints[k].value, expected[k]) << k;
}

TEST(Utf8, StrictErrorsNameTheByteOffsetAndTheProblem) {
    EXPECT_EQ(errorOf("0123456789abcdefg\x80"),
              "invalid UTF-8 at byte 17: unexpected continuation byte 0x80");
    EXPECT_EQ(errorOf("\xC0\xAF"),
              "invalid UTF-8 at byte 0: overlong encoding (lead byte 0xC0 only encodes "
              "U+0000..U+007F)");
    EXPECT_EQ(errorOf("ab\xE0\x80\xAF"), "invalid UTF-8 at byte 2: overlong encoding (0xE0 0x80)");
    EXPECT_EQ(errorOf("\xF0\x8F\xBF\xBF"),
              "invalid UTF-8 at byte 0: overlong encoding (0xF0 0x8F)");
    EXPECT_EQ(errorOf("\xED\xA0\x80"),
              "invalid UTF-8 at byte 0: encodes a UTF-16 surrogate (0xED 0xA0)");
    EXPECT_EQ(errorOf("\xF4\x90\x80\x80"),
              "invalid UTF-8 at byte 0: encodes a code point above U+10FFFF (0xF4 0x90)");
    EXPECT_EQ(errorOf("\xF5\x80\x80\x80"),
              "invalid UTF-8 at byte 0: lead byte 0xF5 would encode a code point above U+10FFFF");
    EXPECT_EQ(errorOf("\xFF"), "invalid UTF-8 at byte 0: byte 0xFF never occurs in UTF-8");
    EXPECT_EQ(errorOf("x\xD0"),
              "invalid UTF-8 at byte 1: the 2-byte sequence starting with 0xD0 is cut short by "
              "the end of the text");
    EXPECT_EQ(errorOf("\xE2\x82"
                      "A"),
              "invalid UTF-8 at byte 0: the 3-byte sequence starting with 0xE2 expects a "
              "continuation byte at byte 2, got 0x41");
    try {
        decodeUtf8("мама\x80");
        FAIL();
    } catch (const Utf8Error& e) {
        EXPECT_EQ(e.offset(), 8u);
        EXPECT_EQ(e.reason(), "unexpected continuation byte 0x80");
    }
}

TEST(Utf8, LenientReplacesEachMaximalSubpartAndRecordsIt) {
    const DecodedText d = decodeUtf8(
        "a\xE1\x80"
        "b\xFF"
        "c",
        Utf8Mode::Lenient);
    ASSERT_EQ(d.codePoints.size(), 5u);
    EXPECT_EQ(d.codePoints[1].value, kReplacementCharacter);
    EXPECT_EQ(d.codePoints[1].offset, 1u);
    EXPECT_EQ(d.codePoints[1].length, 2u);  // E1 80 is one truncated sequence
    EXPECT_EQ(d.codePoints[2].value, U'b');
    EXPECT_EQ(d.codePoints[3].offset, 4u);
    EXPECT_EQ(d.codePoints[3].length, 1u);
    ASSERT_EQ(d.replacements.size(), 2u);
    EXPECT_EQ(d.replacements[0].offset, 1u);
    EXPECT_EQ(d.replacements[1].message(),
              "invalid UTF-8 at byte 4: byte 0xFF never occurs in UTF-8");
    // An overlong three-byte form is three ill-formed pieces (E0 never takes 80 second).
    EXPECT_EQ(decodeUtf8("\xE0\x80\x80", Utf8Mode::Lenient).replacements.size(), 3u);
}

TEST(Utf8, EncodesWhatItDecodes) {
    const std::string text = "Aя€😀\x7F";
    std::string again;
    for (const CodePoint& cp : decodeUtf8(text).codePoints) appendUtf8(again, cp.value);
    EXPECT_EQ(again, text);
    std::string bad;
    appendUtf8(bad, 0xD800);
    EXPECT_EQ(bad, "\xEF\xBF\xBD");
    EXPECT_EQ(codePointName(U'ё'), "U+0451");
    EXPECT_EQ(codePointName(0x1F600), "U+1F600");
}

TEST(Utf8, LineIndexGivesLineAndCodePointColumn) {
    const std::string text = "ab\nвг\r\nд";
    const LineIndex index(text);
    const auto lc = [&](std::size_t offset) {
        const LineColumn p = index.at(offset);
        return std::to_string(p.line) + ":" + std::to_string(p.column);
    };
    EXPECT_EQ(lc(0), "1:1");
    EXPECT_EQ(lc(2), "1:3");
    EXPECT_EQ(lc(3), "2:1");
    EXPECT_EQ(lc(5), "2:2");  // г is the second character of its line
    EXPECT_EQ(lc(7), "2:3");  // the \r
    EXPECT_EQ(lc(9), "3:1");
    EXPECT_EQ(lc(11), "3:2");  // the end of the text
}

TEST(CaseFold, LowersLatinCyrillicAndGreekByTable) {
    const std::pair<char32_t, char32_t> pairs[] = {
        {U'A', U'a'}, {U'Z', U'z'}, {U'Ä', U'ä'}, {U'Þ', U'þ'}, {U'Ÿ', U'ÿ'},
        {U'Ł', U'ł'}, {U'Ž', U'ž'}, {U'Ā', U'ā'}, {U'İ', U'i'}, {U'Ω', U'ω'},
        {U'Ά', U'ά'}, {U'А', U'а'}, {U'Я', U'я'}, {U'Ё', U'ё'}, {U'Ї', U'ї'},
        {U'Ў', U'ў'}, {U'Ґ', U'ґ'}, {U'Ӂ', U'ӂ'}, {U'Ӏ', U'ӏ'}, {U'Ѣ', U'ѣ'}};
    for (const auto& [upper, lower] : pairs) {
        EXPECT_EQ(toLowerCase(upper), lower) << codePointName(upper);
        EXPECT_EQ(toLowerCase(lower), lower) << codePointName(lower);
    }
    for (char32_t same : {U'×', U'ß', U'7', U'ĸ', U'ё', U'е', U'ı', U'ŉ'})
        EXPECT_EQ(toLowerCase(same), same) << codePointName(same);
    EXPECT_EQ(toLowerCase(std::string_view("МАМА Мыла ЁЛКУ, Ärger")), "мама мыла ёлку, ärger");
}

}  // namespace
}  // namespace articula
