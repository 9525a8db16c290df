// PocketSphinx's phone-level alignment of English (pocketsphinx_alignment.hpp) on a real
// LibriVox clip (tests/data/speech/librivox/0930.wav): the phones where pocketsphinx_continuous
// puts them (PLATFORM.md section 8: m of "made" 1.31-1.38 s, b of "amiable" 2.03-2.10 s), as
// eSpeak mnemonics, no word under 40 ms; Auto picks it for English only.
#include "articula/align/pocketsphinx_alignment.hpp"

#include <gtest/gtest.h>

#include "articula/align/pocketsphinx_recognition.hpp"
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

TEST(PocketSphinxPhoneLoop, HearsPhonesOnlyWhereThereIsSpeech) {
    SKIP_WITHOUT_POCKETSPHINX();
    // 0930: 0.22 s of lead-in silence, speech to ~3.0 s, then silence to 3.29 s.
    AudioClip clip = clip0930();
    // One more second of silence in the middle: the mouth must rest there.
    const auto at = static_cast<std::size_t>(1.5 * clip.sampleRate);
    clip.samples.insert(clip.samples.begin() + static_cast<long>(at),
                        static_cast<std::size_t>(clip.sampleRate), 0.0f);
    const Alignment a = recognizePhones(clip);
    EXPECT_EQ(a.aligner, "pocketsphinx phone loop");
    ASSERT_GE(a.phonemes.size(), 15u);  // ~32 phones spoken
    bool closure = false;
    for (const AlignedPhoneme& p : a.phonemes) {
        EXPECT_FALSE(p.mnemonic.empty());
        EXPECT_GE(p.start, 0.15) << p.mnemonic;
        EXPECT_TRUE(p.end <= 1.5 + 0.05 || p.start >= 2.5 - 0.05)
            << p.mnemonic << " " << p.start << "-" << p.end;
        closure = closure || p.mnemonic == "m" || p.mnemonic == "b" || p.mnemonic == "p";
    }
    EXPECT_TRUE(closure);  // "might", "been made", "amiable", "himself"
    for (std::size_t k = 1; k < a.phonemes.size(); ++k)
        EXPECT_GE(a.phonemes[k].start, a.phonemes[k - 1].end - 1e-9);
}

TEST(PocketSphinxAlignment, ArpabetToESpeak) {
    EXPECT_EQ(espeakMnemonicOfArpabet("AH"), "V");
    EXPECT_EQ(espeakMnemonicOfArpabet("ER"), "3:");
    EXPECT_EQ(espeakMnemonicOfArpabet("M"), "m");
    EXPECT_EQ(espeakMnemonicOfArpabet("XX"), "");
}

}  // namespace
}  // namespace articula
