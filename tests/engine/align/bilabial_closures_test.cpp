// Closures read off the signal (bilabial_closures.hpp) and the mouth's lead (aligned_source.hpp):
// on a synthetic "a p a" / "a m a" whose closure is known to the sample, the aligner's late
// boundaries move onto the closure; with a lead every shape starts early but the vowel after
// the closure still starts on its burst.
#include "articula/align/bilabial_closures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "articula/align/aligned_source.hpp"
#include "articula/speech/pipeline.hpp"
#include "speech_test_library.hpp"

namespace articula {
namespace {

constexpr int kRate = 16000;
constexpr double kPi = 3.14159265358979323846;

// A vowel (200, 1200, 2500 Hz) with, from 0.30 to 0.38 s, a closure: silence then a 10 ms
// burst of noise (p), or a 250 Hz murmur (m), then the vowel again to 0.7 s.
AudioClip closureClip(bool nasal) {
    AudioClip c;
    c.sampleRate = kRate;
    unsigned noise = 12345;
    for (int n = 0; n < static_cast<int>(0.7 * kRate); ++n) {
        const double t = static_cast<double>(n) / kRate;
        noise = noise * 1103515245u + 12345u;
        const double white = (static_cast<double>((noise >> 16) & 0x7fff) / 16384.0) - 1.0;
        double v = 0.1 * (std::sin(2 * kPi * 200 * t) + std::sin(2 * kPi * 1200 * t) +
                          std::sin(2 * kPi * 2500 * t));
        if (t >= 0.30 && t < 0.38)
            v = nasal ? 0.2 * std::sin(2 * kPi * 250 * t) : 1e-4 * white;
        else if (!nasal && t >= 0.38 && t < 0.39)
            v = 0.3 * white;
        c.samples.push_back(static_cast<float>(v));
    }
    return c;
}

Alignment lateAlignment(const char* closure) {
    Alignment a;
    a.duration = 0.7;
    a.words = {AlignedWord{"apa", 0, 3, 0, 0.7, 1.0}};
    // The aligner closes 30 ms late and opens 20 ms early (as DTW did on LibriVox).
    a.phonemes = {AlignedPhoneme{"a", 0.0, 0.33, 0}, AlignedPhoneme{closure, 0.33, 0.36, 0},
                  AlignedPhoneme{"a", 0.36, 0.7, 0}};
    return a;
}

TEST(BilabialClosures, AStopIsShutFromItsGapToItsBurst) {
    Alignment a = lateAlignment("p");
    EXPECT_EQ(placeBilabialClosures(a, closureClip(false)), 1u);
    EXPECT_NEAR(a.phonemes[1].start, 0.30, 0.01);
    EXPECT_NEAR(a.phonemes[1].end, 0.38, 0.01);
    EXPECT_DOUBLE_EQ(a.phonemes[0].end, a.phonemes[1].start);  // the neighbours follow
    EXPECT_DOUBLE_EQ(a.phonemes[2].start, a.phonemes[1].end);
}

TEST(BilabialClosures, AnMIsShutThroughItsMurmur) {
    Alignment a = lateAlignment("m");
    EXPECT_EQ(placeBilabialClosures(a, closureClip(true)), 1u);
    EXPECT_NEAR(a.phonemes[1].start, 0.30, 0.01);
    EXPECT_NEAR(a.phonemes[1].end, 0.38, 0.01);
}

TEST(BilabialClosures, TheLipsNeverOpenBeforeTheBurst) {
    // The burst starts at 0.38 s exactly; a centred window's rise reads it ~4 ms early.
    Alignment a = lateAlignment("p");
    placeBilabialClosures(a, closureClip(false));
    EXPECT_GE(a.phonemes[1].end, 0.38 - 0.0005);
    EXPECT_LE(a.phonemes[1].end, 0.3825);
    Alignment m = lateAlignment("m");
    placeBilabialClosures(m, closureClip(true));
    EXPECT_GE(m.phonemes[1].end, 0.38 - 0.0005);
}

TEST(BilabialClosures, AnEdgeMovesOnlyWhereTheSignalShowsIt) {
    // An n's murmur (low, like the m's) runs into the m: the shutting is not heard, the
    // opening is. The model's closure start stays, its late release moves onto the vowel.
    AudioClip clip = closureClip(true);
    for (int n = static_cast<int>(0.25 * kRate); n < static_cast<int>(0.30 * kRate); ++n)
        clip.samples[static_cast<std::size_t>(n)] =
            static_cast<float>(0.2 * std::sin(2 * kPi * 250.0 * n / kRate));
    Alignment a;
    a.duration = 0.7;
    a.words = {AlignedWord{"anma", 0, 4, 0, 0.7, 1.0}};
    a.phonemes = {AlignedPhoneme{"a", 0.0, 0.25, 0}, AlignedPhoneme{"n", 0.25, 0.32, 0},
                  AlignedPhoneme{"m", 0.32, 0.36, 0}, AlignedPhoneme{"a", 0.36, 0.7, 0}};
    ClosureOptions trained;  // PocketSphinx's reach (forced_alignment.cpp)
    trained.searchSeconds = 0.02;
    trained.reachSeconds = 0.03;
    EXPECT_EQ(placeBilabialClosures(a, clip, trained), 1u);
    EXPECT_DOUBLE_EQ(a.phonemes[2].start, 0.32);
    EXPECT_NEAR(a.phonemes[2].end, 0.38, 0.003);
    EXPECT_DOUBLE_EQ(a.phonemes[3].start, a.phonemes[2].end);
}

TEST(BilabialClosures, NoDipNoMoveAndAnchorsWin) {
    AudioClip flat = closureClip(false);
    for (std::size_t n = 0; n < flat.samples.size(); ++n)
        flat.samples[n] = static_cast<float>(0.3 * std::sin(2 * kPi * 1200.0 * n / kRate));
    Alignment a = lateAlignment("b");
    EXPECT_EQ(placeBilabialClosures(a, flat), 0u);
    EXPECT_DOUBLE_EQ(a.phonemes[1].start, 0.33);
    Alignment anchored = lateAlignment("b");
    EXPECT_EQ(placeBilabialClosures(anchored, closureClip(false), {}, {{1, 0.33}}), 0u);
    EXPECT_DOUBLE_EQ(anchored.phonemes[1].start, 0.33);
}

TEST(BilabialClosures, WhichPhonemesAreClosures) {
    for (const char* m : {"p", "b", "m", "p;", "b;", "m;", "m-"})
        EXPECT_TRUE(isBilabialClosure(m)) << m;
    for (const char* m : {"pf", "t", "n", "", "a", "mj"}) EXPECT_FALSE(isBilabialClosure(m)) << m;
}

TEST(AlignedRecordingSource, TheMouthLeadsButAClosureOpensOnItsBurst) {
    Alignment a = lateAlignment("p");
    a.phonemes = {AlignedPhoneme{"a", 0.10, 0.30, 0}, AlignedPhoneme{"p", 0.30, 0.38, 0},
                  AlignedPhoneme{"a", 0.38, 0.70, 0}};
    PoseLibrary library = test::speechTestLibrary();
    library.espeak = EspeakSettings{"en", {{"a", "а"}, {"p", "м"}}};
    SpeechOptions options;
    options.restPadding = 0;
    const Speech led = speak("apa", library, options, AlignedRecordingSource(a, "apa", 0.06));
    const Timeline& t = led.timeline;
    // The first vowel starts 60 ms early (into the lead-in), the closure 60 ms before its gap,
    // the vowel after it exactly on the burst.
    EXPECT_EQ(t.sounds()[t.soundAt(0.05)].sound.pose, test::kA);
    EXPECT_EQ(t.sounds()[t.soundAt(0.25)].sound.pose, test::kM);
    EXPECT_EQ(t.sounds()[t.soundAt(0.375)].sound.pose, test::kM);
    EXPECT_EQ(t.sounds()[t.soundAt(0.385)].sound.pose, test::kA);
    const Speech plain = speak("apa", library, options, AlignedRecordingSource(a, "apa"));
    EXPECT_EQ(plain.timeline.sounds()[plain.timeline.soundAt(0.25)].sound.pose, test::kA);
}

TEST(AlignedRecordingSource, AnMBeforeAPauseHoldsTheLipsShut) {
    // "am" then silence: the lips stay shut 0.25 s into the pause, then rest; a final p
    // opens on its burst.
    PoseLibrary library = test::speechTestLibrary();
    library.espeak = EspeakSettings{"en", {{"a", "а"}, {"p", "м"}, {"m", "м"}}};
    SpeechOptions options;
    options.restPadding = 0;
    for (const char* closure : {"m", "p"}) {
        Alignment a;
        a.duration = 1.0;
        a.words = {AlignedWord{"am", 0, 2, 0.1, 0.38, 1.0}};
        a.phonemes = {AlignedPhoneme{"a", 0.10, 0.30, 0}, AlignedPhoneme{closure, 0.30, 0.38, 0}};
        const Speech s = speak("am", library, options, AlignedRecordingSource(a, "am", 0.04));
        const Timeline& t = s.timeline;
        const bool nasal = closure[0] == 'm';
        EXPECT_EQ(t.sounds()[t.soundAt(0.55)].sound.pose, nasal ? test::kM : test::kRest)
            << closure;
        EXPECT_EQ(t.sounds()[t.soundAt(0.70)].sound.pose, test::kRest) << closure;
    }
}

}  // namespace
}  // namespace articula
