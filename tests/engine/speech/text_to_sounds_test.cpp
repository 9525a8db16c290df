#include "articula/speech/text_to_sounds.hpp"

#include <gtest/gtest.h>

#include "articula/io/utf8.hpp"
#include "speech_test_library.hpp"

namespace articula {
namespace {

using test::speechTestLibrary;

// "м а , м" style summary: keys, with pauses as "_<duration ms>".
std::string keys(const SoundSequence& seq) {
    std::string out;
    for (const Sound& s : seq.sounds) {
        if (!out.empty()) out += ' ';
        if (s.kind == Sound::Kind::Pause) {
            out += '_';
            out += std::to_string(static_cast<int>(s.duration * 1000 + 0.5));
        } else {
            out += s.key;
        }
    }
    return out;
}

TEST(TextToSounds, EachLetterIsASoundWithItsSourceBytes) {
    const PoseLibrary lib = speechTestLibrary();
    const SoundSequence seq = textToSounds("мама", lib);
    ASSERT_EQ(seq.sounds.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
        const Sound& s = seq.sounds[k];
        EXPECT_EQ(s.kind, Sound::Kind::Letter);
        EXPECT_EQ(s.key, k % 2 ? "а" : "м");
        EXPECT_EQ(s.text, s.key);
        EXPECT_EQ(s.offset, 2 * k);
        EXPECT_EQ(s.length, 2u);
        EXPECT_EQ(s.duration, 0.2);
        EXPECT_EQ(s.pose, k % 2 ? test::kA : test::kM);
    }
    EXPECT_TRUE(seq.reports.empty());
}

TEST(TextToSounds, PoseDurationAndRateSetTheLength) {
    PoseLibrary lib = speechTestLibrary();
    lib.poses[test::kA].duration = 0.3;
    TextOptions options;
    options.rate = 2.0;
    const SoundSequence seq = textToSounds("ма м", lib, options);
    ASSERT_EQ(seq.sounds.size(), 4u);
    EXPECT_DOUBLE_EQ(seq.sounds[0].duration, 0.1);
    EXPECT_DOUBLE_EQ(seq.sounds[1].duration, 0.15);
    EXPECT_DOUBLE_EQ(seq.sounds[2].duration, 0.04);  // the word pause is scaled too
    options.rate = 0;
    EXPECT_THROW(textToSounds("м", lib, options), std::invalid_argument);
}

TEST(TextToSounds, CaseIsFoldedAndTheTextKeepsTheOriginal) {
    const PoseLibrary lib = speechTestLibrary();
    const SoundSequence seq = textToSounds("МаМА", lib);
    EXPECT_EQ(keys(seq), "м а м а");
    EXPECT_EQ(seq.sounds[0].text, "М");
    EXPECT_EQ(seq.sounds[1].text, "а");
}

TEST(TextToSounds, AliasesMapLettersToPosesAndYoIsNotE) {
    const PoseLibrary lib = speechTestLibrary();
    const SoundSequence seq = textToSounds("ЁЁё", lib);
    EXPECT_EQ(keys(seq), "о о о");
    EXPECT_EQ(seq.sounds[0].pose, test::kO);
    EXPECT_EQ(seq.sounds[0].text, "Ё");
    // Decomposed ё (е + U+0308) is composed first; е itself has no pose here.
    const SoundSequence decomposed = textToSounds("Е\xCC\x88м", lib);
    EXPECT_EQ(keys(decomposed), "о м");
    EXPECT_EQ(decomposed.sounds[0].length, 4u);
    EXPECT_TRUE(decomposed.reports.empty());
}

TEST(TextToSounds, LongestMatchWinsForMultiLetterKeys) {
    const PoseLibrary lib = speechTestLibrary();
    const SoundSequence seq = textToSounds("джадаДЗа", lib);
    EXPECT_EQ(keys(seq), "дж а д а дж а");
    EXPECT_EQ(seq.sounds[0].text, "дж");
    EXPECT_EQ(seq.sounds[0].length, 4u);
    EXPECT_EQ(seq.sounds[4].text, "ДЗ");  // an alias of two letters, upper case
    EXPECT_EQ(seq.sounds[4].pose, test::kDzh);
    EXPECT_EQ(seq.sounds[4].offset, 10u);
}

TEST(TextToSounds, SpacesAndPunctuationBecomePauses) {
    const PoseLibrary lib = speechTestLibrary();
    EXPECT_EQ(keys(textToSounds("ам ма", lib)), "а м _80 м а");
    EXPECT_EQ(keys(textToSounds("ам,ма", lib)), "а м _250 м а");
    EXPECT_EQ(keys(textToSounds("ам;ма:ам—ма–ам", lib)), "а м _250 м а _250 а м _250 м а _250 а м");
    EXPECT_EQ(keys(textToSounds("ам.ма!ам?ма…", lib)), "а м _450 м а _450 а м _450 м а _450");
    EXPECT_EQ(keys(textToSounds("ам\nма\tам\u00A0ма", lib)), "а м _80 м а _80 а м _80 м а");
    const SoundSequence pause = textToSounds("ам, ма", lib);
    EXPECT_EQ(pause.sounds[2].key, "rest");
    EXPECT_EQ(pause.sounds[2].pose, test::kRest);
    EXPECT_EQ(pause.sounds[2].text, ", ");
    EXPECT_EQ(pause.sounds[2].offset, 4u);
    EXPECT_EQ(pause.sounds[2].length, 2u);
}

TEST(TextToSounds, ConsecutiveSeparatorsCollapseToTheLongestPause) {
    const PoseLibrary lib = speechTestLibrary();
    EXPECT_EQ(keys(textToSounds("ам  —  ма", lib)), "а м _250 м а");
    EXPECT_EQ(keys(textToSounds("ам!!! ... ма", lib)), "а м _450 м а");
    const SoundSequence seq = textToSounds("м «а», - м", lib);
    EXPECT_EQ(keys(seq), "м _80 а _250 м");
    EXPECT_EQ(seq.sounds[1].text, " ");
    EXPECT_EQ(seq.sounds[3].text, ", - ");  // a pause spans its first to last separator
    EXPECT_TRUE(seq.reports.empty());
}

TEST(TextToSounds, HyphensJoinWordsButASpacedHyphenIsADash) {
    const PoseLibrary lib = speechTestLibrary();
    EXPECT_EQ(keys(textToSounds("ам-ма", lib)), "а м м а");
    EXPECT_EQ(keys(textToSounds("ам - ма", lib)), "а м _250 м а");
    EXPECT_EQ(keys(textToSounds("- ма", lib)), "_250 м а");
}

TEST(TextToSounds, SilentMarksMakeNoSoundAndNoReport) {
    const PoseLibrary lib = speechTestLibrary();
    const SoundSequence seq = textToSounds("\xEF\xBB\xBF\"ма\xCC\x81ма\"(м)", lib);  // BOM, stress
    EXPECT_EQ(keys(seq), "м а м а м");
    EXPECT_EQ(seq.sounds[1].text, "а\xCC\x81");  // the stress mark belongs to its vowel
    EXPECT_TRUE(seq.reports.empty());
}

TEST(TextToSounds, UnknownCharactersAreReportedAndSkipped) {
    const PoseLibrary lib = speechTestLibrary();
    const SoundSequence seq = textToSounds("м7аж%", lib);
    EXPECT_EQ(keys(seq), "м а");
    ASSERT_EQ(seq.reports.size(), 3u);
    EXPECT_EQ(seq.reports[0].kind, TextReport::Kind::Number);
    EXPECT_EQ(seq.reports[0].offset, 2u);
    EXPECT_EQ(seq.reports[0].text, "7");
    EXPECT_FALSE(seq.reports[0].spokenAsFallback);
    EXPECT_EQ(seq.reports[1].kind, TextReport::Kind::UnknownCharacter);
    EXPECT_EQ(seq.reports[1].message, "byte 5: no pose for 'ж' (U+0436) in 'м7аж%'; skipped");
    EXPECT_EQ(seq.reports[2].offset, 7u);
    // The word "rest" is text, not the rest pose.
    const SoundSequence latin = textToSounds("rest", lib);
    EXPECT_TRUE(latin.sounds.empty());
    EXPECT_EQ(latin.reports.size(), 4u);
    // A skipped character between two spaces leaves one pause.
    const SoundSequence spaced = textToSounds("м 7 а", lib);
    EXPECT_EQ(keys(spaced), "м _80 а");
    EXPECT_EQ(spaced.sounds[1].text, " 7 ");
    EXPECT_EQ(textToSounds("м\x01", lib).reports[0].message,
              "byte 2: no pose for U+0001 in 'м\\x01'; skipped");
    // A letter alone is its own word: no "in".
    EXPECT_EQ(textToSounds("м ж", lib).reports[0].message,
              "byte 3: no pose for 'ж' (U+0436); skipped");
}

TEST(TextToSounds, AReportNamesTheLetterAndTheWordItIsIn) {
    const PoseLibrary lib = speechTestLibrary();
    const SoundSequence seq = textToSounds("мама hello", lib);
    ASSERT_EQ(seq.reports.size(), 5u);
    EXPECT_EQ(seq.reports[0].message, "byte 9: no pose for 'h' (U+0068) in 'hello'; skipped");
    EXPECT_EQ(seq.reports[4].message, "byte 13: no pose for 'o' (U+006F) in 'hello'; skipped");
    // A long word is shown by its first 32 characters.
    const std::string longWord(40, 'x');
    EXPECT_EQ(textToSounds(longWord, lib).reports[39].message,
              "byte 39: no pose for 'x' (U+0078) in '" + std::string(32, 'x') + "\u2026'; skipped");
}

TEST(TextToSounds, ANumberIsOneReportSayingItIsNotSpoken) {
    const PoseLibrary lib = speechTestLibrary();
    const SoundSequence seq = textToSounds("мама 2026, 2,5м", lib);
    EXPECT_EQ(keys(seq), "м а м а _250 м");
    ASSERT_EQ(seq.reports.size(), 2u);
    EXPECT_EQ(seq.reports[0].kind, TextReport::Kind::Number);
    EXPECT_EQ(seq.reports[0].offset, 9u);
    EXPECT_EQ(seq.reports[0].length, 4u);
    EXPECT_EQ(seq.reports[0].text, "2026");
    EXPECT_EQ(seq.reports[0].message,
              "byte 9: the number '2026' in '2026,' is not spoken: letters have no number words "
              "(write it in words, or speak with the eSpeak source, which reads numbers); skipped");
    EXPECT_EQ(seq.reports[1].text, "2,5");  // a comma between digits is part of the number
    EXPECT_NE(seq.reports[1].message.find("the number '2,5' in '2,5м' is not spoken"),
              std::string::npos);
    // With a fallback pose, each digit is spoken as it.
    PoseLibrary fallback = lib;
    fallback.unknown = UnknownPolicy::Fallback;
    fallback.fallbackPose = "а";
    const SoundSequence spoken = textToSounds("3.14", fallback);
    EXPECT_EQ(keys(spoken), "а а а");
    ASSERT_EQ(spoken.reports.size(), 1u);
    EXPECT_TRUE(spoken.reports[0].spokenAsFallback);
    EXPECT_NE(spoken.reports[0].message.find("its digits are spoken as the fallback pose 'а'"),
              std::string::npos);
}

TEST(TextToSounds, UnknownCharactersCanFallBackToAPose) {
    PoseLibrary lib = speechTestLibrary();
    lib.unknown = UnknownPolicy::Fallback;
    lib.fallbackPose = "а";
    const SoundSequence seq = textToSounds("м7", lib);
    EXPECT_EQ(keys(seq), "м а");
    EXPECT_EQ(seq.sounds[1].text, "7");
    EXPECT_EQ(seq.sounds[1].pose, test::kA);
    ASSERT_EQ(seq.reports.size(), 1u);
    EXPECT_TRUE(seq.reports[0].spokenAsFallback);
    EXPECT_TRUE(seq.reports[0].spokenAsFallback);
    const SoundSequence letter = textToSounds("м%", lib);
    EXPECT_EQ(letter.reports[0].message,
              "byte 2: no pose for '%' (U+0025) in 'м%'; spoken as the fallback pose 'а'");
    lib.fallbackPose = "ж";
    EXPECT_THROW(textToSounds("м", lib), std::invalid_argument);
}

TEST(TextToSounds, InvalidUtf8IsAnErrorOrReplacedAndReported) {
    const PoseLibrary lib = speechTestLibrary();
    try {
        textToSounds(
            "мам\x80"
            "а",
            lib);
        FAIL();
    } catch (const Utf8Error& e) {
        EXPECT_EQ(e.offset(), 6u);
        EXPECT_EQ(std::string(e.what()),
                  "invalid UTF-8 at byte 6: unexpected continuation byte 0x80");
    }
    TextOptions lenient;
    lenient.lenient = true;
    const SoundSequence seq = textToSounds(
        "мам\x80"
        "а",
        lib, lenient);
    EXPECT_EQ(keys(seq), "м а м а");
    EXPECT_EQ(seq.sounds[3].offset, 7u);
    ASSERT_EQ(seq.reports.size(), 1u);
    EXPECT_EQ(seq.reports[0].kind, TextReport::Kind::InvalidUtf8);
    EXPECT_EQ(seq.reports[0].offset, 6u);
    EXPECT_EQ(seq.reports[0].message,
              "byte 6: invalid UTF-8: unexpected continuation byte 0x80 in 'мам\xEF\xBF\xBDа'; "
              "skipped");
    // With a fallback the replaced bytes are spoken, and the sound's text is valid UTF-8.
    PoseLibrary fallback = lib;
    fallback.unknown = UnknownPolicy::Fallback;
    fallback.fallbackPose = "а";
    const SoundSequence spoken = textToSounds("м\xFF", fallback, lenient);
    EXPECT_EQ(keys(spoken), "м а");
    EXPECT_EQ(spoken.sounds[1].text, "\xEF\xBF\xBD");
    EXPECT_EQ(spoken.sounds[1].length, 1u);
}

TEST(TextToSounds, PauseOverridesAndEmptyText) {
    const PoseLibrary lib = speechTestLibrary();
    TextOptions options;
    options.wordPause = 0.0;
    options.sentencePause = 1.0;
    EXPECT_EQ(keys(textToSounds("ам ма. ам", lib, options)), "а м м а _1000 а м");
    options.commaPause = -1;
    EXPECT_THROW(textToSounds("ам", lib, options), std::invalid_argument);
    EXPECT_TRUE(textToSounds("", lib).sounds.empty());
    EXPECT_EQ(keys(textToSounds("   ", lib)), "_80");
}

TEST(TextToSounds, AnAliasToAMissingPoseIsRefused) {
    PoseLibrary lib = speechTestLibrary();
    lib.aliases["щ"] = "ш";
    try {
        textToSounds("м", lib);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "alias 'щ' -> 'ш': the library has no pose 'ш'");
    }
}

}  // namespace
}  // namespace articula
