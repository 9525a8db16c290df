// PocketSphinx's phone-level alignment of English (pocketsphinx_alignment.hpp) on a real
// LibriVox clip (tests/data/speech/librivox/0930.wav): the phones where pocketsphinx_continuous
// puts them (PLATFORM.md section 8: m of "made" 1.31-1.38 s, b of "amiable" 2.03-2.10 s), as
// eSpeak mnemonics, no word under 40 ms; Auto picks it for English only.
#include "articula/align/pocketsphinx_alignment.hpp"

#include <gtest/gtest.h>

#include "articula/audio/audio_file.hpp"

namespace articula {
namespace {

#define SKIP_WITHOUT_POCKETSPHINX() \
    if (!pocketsphinxAvailable()) GTEST_SKIP() << "built without PocketSphinx"

const char* kText = "he might even have been made amiable himself";

AudioClip clip0930() {
    return readAudioFile(ARTICULA_TEST_DATA "/speech/librivox/0930.wav");
}

TEST(PocketSphinxAlignment, PhonesWhereTheModelHearsThemAsESpeakMnemonics) {
    SKIP_WITHOUT_POCKETSPHINX();
    const Alignment a = alignWithPocketSphinx(clip0930(), kText);
    ASSERT_EQ(a.words.size(), 8u);
    EXPECT_EQ(a.words[5].text, "made");
    std::size_t ms = 0;
    for (const AlignedPhoneme& p : a.phonemes) {
        EXPECT_FALSE(p.mnemonic.empty());
        if (p.word == 5 && p.mnemonic == "m") {
            EXPECT_NEAR(p.start, 1.31, 0.015);
            EXPECT_NEAR(p.end, 1.38, 0.015);
            ++ms;
        }
        if (p.word == 6 && p.mnemonic == "b") {
            EXPECT_NEAR(p.start, 2.03, 0.015);
        }
    }
    EXPECT_EQ(ms, 1u);
    EXPECT_EQ(a.phonemes.front().mnemonic, "h");
    EXPECT_EQ(a.phonemes[1].mnemonic, "i:");
    for (const AlignedWord& w : a.words) EXPECT_GE(w.end - w.start, 0.04) << w.text;
}

TEST(PocketSphinxAlignment, AutoIsPocketSphinxForEnglishUnknownWordsByESpeakDtwOnRequest) {
    SKIP_WITHOUT_POCKETSPHINX();
    const AudioClip clip = clip0930();
    AlignOptions o;
    o.voice = "en-us";
    AlignmentStats stats;
    alignRecording(clip, kText, o, {}, &stats);
    EXPECT_EQ(stats.aligner, "pocketsphinx");
    // A word CMUdict lacks is spoken with eSpeak NG's phonemes, as the model's phones.
    const Alignment unknown =
        alignRecording(clip, "he might even have been made amiable himselfz", o, {}, &stats);
    EXPECT_EQ(stats.aligner, "pocketsphinx") << stats.fallback;
    EXPECT_EQ(unknown.words.back().text, "himselfz");
    EXPECT_NEAR(unknown.words.back().start, 2.26, 0.03);
    o.aligner = AlignerKind::Dtw;
    alignRecording(clip, kText, o, {}, &stats);
    EXPECT_EQ(stats.aligner, "dtw");
    EXPECT_TRUE(pocketsphinxUnknownWords("Hello, himselfz world").empty());
}

TEST(PocketSphinxAlignment, AWordTheActorDoesNotSayIsLowConfidence) {
    SKIP_WITHOUT_POCKETSPHINX();
    const AudioClip clip = clip0930();
    AlignOptions o;
    o.aligner = AlignerKind::PocketSphinx;
    const Alignment right = alignRecording(clip, kText, o);
    std::size_t flagged = 0;  // the phones the path squeezed (4 of 32)
    for (const AlignedPhoneme& p : right.phonemes) flagged += p.lowConfidence;
    EXPECT_GT(flagged, 0u);
    EXPECT_LE(flagged, right.phonemes.size() / 4);
    // "not" is not in the recording: the path squeezes it in, its frames hardly match.
    const Alignment wrong =
        alignRecording(clip, "he might not even have been made amiable himself", o);
    ASSERT_EQ(wrong.words.size(), 9u);
    const AlignedWord& added = wrong.words[2];
    EXPECT_EQ(added.text, "not");
    EXPECT_LT(added.confidence, 0.5);
    bool marked = false;
    for (const TimeSpan& s : wrong.lowConfidenceSpans)
        marked = marked || (s.start < added.end && added.start < s.end);
    EXPECT_TRUE(marked);
    for (const AlignedPhoneme& p : wrong.phonemes) {
        if (p.word == 2) {
            EXPECT_TRUE(p.lowConfidence) << p.mnemonic;
        }
    }
}

TEST(PocketSphinxAlignment, ArpabetToESpeak) {
    EXPECT_EQ(espeakMnemonicOfArpabet("AH"), "V");
    EXPECT_EQ(espeakMnemonicOfArpabet("ER"), "3:");
    EXPECT_EQ(espeakMnemonicOfArpabet("M"), "m");
    EXPECT_EQ(espeakMnemonicOfArpabet("XX"), "");
}

}  // namespace
}  // namespace articula
