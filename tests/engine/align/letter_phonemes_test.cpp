// Letters on the phonemes they are (letter_phonemes.hpp), with eSpeak NG's own phonemes of
// Russian and Ukrainian words: silent ь ъ, я ю е ё є ї as j + vowel, щ one or two sounds.
#include "articula/align/letter_phonemes.hpp"

#include <gtest/gtest.h>

namespace articula {
namespace {

std::vector<std::string> split(const std::string& s) {  // UTF-8 characters
    std::vector<std::string> out;
    for (std::size_t k = 0; k < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[k]);
        const std::size_t n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        out.push_back(s.substr(k, n));
        k += n;
    }
    return out;
}

std::string spans(const std::string& word, const std::vector<std::string>& phonemes) {
    const auto r = lettersToPhonemes(split(word), phonemes);
    if (!r) return "none";
    std::string out;
    for (const LetterSpan& s : *r) out += std::to_string(s.end - s.first);
    return out;
}

TEST(LetterPhonemes, IotatedVowelsAreTwoSoundsAndSoftSignsNone) {
    // семья: s; i m; j 'a (eSpeak ru): с и м ь я -> 1 1 1 0 2.
    EXPECT_EQ(spans("семья", {"s;", "i", "m;", "j", "'a"}), "11102");
    // ёлка: j 'o l k a#
    EXPECT_EQ(spans("ёлка", {"j", "'o", "l", "k", "a#"}), "2111");
    // объём: V b j '8 m -- ъ silent, ё two sounds ('8 is eSpeak's ё after j: o-like).
    EXPECT_EQ(spans("объём", {"V", "b", "j", "'o", "m"}), "11021");
}

TEST(LetterPhonemes, TheClosureStaysOnItsOwnPhoneme) {
    // м'ята (uk): m 'ja -> eSpeak splits j a: м ' я т а -> 1 0 2 1 1; the м is phoneme 0.
    const auto r = lettersToPhonemes(split("м'ята"), {"m", "j", "'a", "t", "a"});
    ASSERT_TRUE(r);
    EXPECT_EQ((*r)[0].first, 0u);
    EXPECT_EQ((*r)[0].end, 1u);
    EXPECT_EQ((*r)[1].end - (*r)[1].first, 0u);
}

TEST(LetterPhonemes, ShchIsOneOrTwoSoundsAndUnrelatedSequencesDoNotFit) {
    EXPECT_EQ(spans("щука", {"S;", "'u", "k", "a"}), "1111");
    EXPECT_EQ(spans("щука", {"S;", "tS;", "'u", "k", "a"}), "2111");
    EXPECT_EQ(spans("мама", {"k", "'i", "t", "s", "E", "r"}), "none");
}

}  // namespace
}  // namespace articula
