// The aligner on an eSpeak "recording" made with another voice variant, pitch and speed,
// with a lead-in and a pause the text has no comma for: boundaries near the truth, the pause
// a pause, anchors exact, the aligned source a timeline in the recording's time.
#include "articula/align/forced_alignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "articula/align/aligned_source.hpp"
#include "articula/align/take_commands.hpp"
#include "articula/speech/pipeline.hpp"
#include "speech_test_library.hpp"

namespace articula {
namespace {

#define SKIP_WITHOUT_ESPEAK() \
    if (!espeakAvailable()) GTEST_SKIP() << kNoEspeakMessage

struct Truth {
    std::string mnemonic;
    double start, end;
};

struct Recording {
    AudioClip clip;
    std::vector<Truth> truth;
    double pauseStart = 0, pauseEnd = 0;
};

// "text1" 0.5 s silence "text2", led by 0.4 s of silence, spoken by en+f3 fast and high.
Recording makeRecording(const std::string& first, const std::string& second) {
    SynthesisOptions o;
    o.voice = "en+f3";
    o.rate = 1.2;
    o.pitch = 75;
    Recording r;
    double at = 0.4;
    r.clip.sampleRate = 22050;
    r.clip.samples.assign(static_cast<std::size_t>(0.4 * 22050), 0.0f);
    for (const std::string* text : {&first, &second}) {
        const Synthesis s = synthesize(*text, o);
        EXPECT_EQ(s.audio.sampleRate, 22050);
        for (const PhonemeEvent& e : s.phonemes)
            if (!isPausePhoneme(e.mnemonic) && e.end > e.start)
                r.truth.push_back({e.mnemonic, at + e.start, at + e.end});
        r.clip.samples.insert(r.clip.samples.end(), s.audio.samples.begin(), s.audio.samples.end());
        at += s.audio.duration();
        if (text == &first) {
            r.pauseStart = at;
            r.clip.samples.insert(r.clip.samples.end(), static_cast<std::size_t>(0.5 * 22050),
                                  0.0f);
            at += 0.5;
            r.pauseEnd = at;
        }
    }
    // Faint noise everywhere (a real room is never digitally silent).
    for (std::size_t n = 0; n < r.clip.samples.size(); ++n)
        r.clip.samples[n] += 0.002f * static_cast<float>(((n * 7919) % 1000) / 500.0 - 1.0);
    return r;
}

std::vector<double> startErrors(const Alignment& a, const std::vector<Truth>& truth) {
    std::vector<double> e;
    EXPECT_EQ(a.phonemes.size(), truth.size());
    for (std::size_t k = 0; k < std::min(a.phonemes.size(), truth.size()); ++k) {
        EXPECT_EQ(a.phonemes[k].mnemonic, truth[k].mnemonic) << k;
        e.push_back(std::abs(a.phonemes[k].start - truth[k].start));
    }
    std::sort(e.begin(), e.end());
    return e;
}

TEST(ForcedAlignment, BoundariesNearTheTruthAndTheActorsPauseIsAPause) {
    SKIP_WITHOUT_ESPEAK();
    const std::string first = "The quick brown fox jumps over the lazy dog";
    const std::string second = "and runs away into the woods.";
    const Recording r = makeRecording(first, second);
    AlignOptions o;
    o.voice = "en";
    o.aligner = AlignerKind::Dtw;  // these test the eSpeak NG + DTW aligner
    const Alignment a = alignRecording(r.clip, first + " " + second, o);
    const auto e = startErrors(a, r.truth);
    ASSERT_FALSE(e.empty());
    EXPECT_LE(e[e.size() / 2], 0.020) << "median";
    EXPECT_LE(e[e.size() * 95 / 100], 0.060) << "p95";

    // The pause: a pause span covers the inserted silence, no phoneme lies inside it.
    bool covered = false;
    for (const TimeSpan& p : a.pauses)
        covered |= p.start <= r.pauseStart + 0.05 && p.end >= r.pauseEnd - 0.05;
    EXPECT_TRUE(covered);
    for (const AlignedPhoneme& p : a.phonemes)
        EXPECT_FALSE(p.start > r.pauseStart + 0.05 && p.end < r.pauseEnd - 0.05 && p.end > p.start)
            << p.mnemonic << " " << p.start;
    // The lead-in is rest: nothing starts before the speech does.
    EXPECT_GE(a.phonemes.front().start, 0.35);
    EXPECT_EQ(a.words.size(), 15u);
    EXPECT_EQ(a.words.front().text, "The");
    EXPECT_EQ(a.words.back().text, "woods");
    for (std::size_t k = 1; k < a.phonemes.size(); ++k)
        EXPECT_GE(a.phonemes[k].start, a.phonemes[k - 1].end - 1e-9);
}

TEST(ForcedAlignment, AnchorsAreExactAndTheRestRealignsAroundThem) {
    SKIP_WITHOUT_ESPEAK();
    const Recording r = makeRecording("Hello there my friend", "how are you today?");
    AlignOptions o;
    o.voice = "en";
    o.aligner = AlignerKind::Dtw;  // these test the eSpeak NG + DTW aligner
    const std::string text = "Hello there my friend how are you today?";
    const Alignment free = alignRecording(r.clip, text, o);
    // Pin phoneme 6 at its true start plus 30 ms (as an animator might).
    const std::size_t k = 6;
    const double pinned = r.truth[k].start + 0.03;
    const Alignment fixed = alignRecording(r.clip, text, o, {{k, pinned}});
    EXPECT_DOUBLE_EQ(fixed.phonemes[k].start, pinned);
    EXPECT_DOUBLE_EQ(fixed.phonemes[k - 1].end <= pinned, true);
    // Far from the anchor nothing moves much.
    EXPECT_NEAR(fixed.phonemes.back().start, free.phonemes.back().start, 0.03);
    EXPECT_THROW(alignRecording(r.clip, text, o, {{9999, 0.5}}), std::invalid_argument);
    EXPECT_THROW(alignRecording(r.clip, text, o, {{3, 0.9}, {2, 1.0}}), std::invalid_argument);
}

TEST(ForcedAlignment, RealignAroundACorrectionIsOneUndoableStep) {
    SKIP_WITHOUT_ESPEAK();
    const Recording r = makeRecording("Good morning", "to you all.");
    Take take;
    take.recording = "line.wav";
    take.transcript = "Good morning to you all.";
    take.voice = "en";
    AlignOptions o;
    o.voice = "en";
    o.aligner = AlignerKind::Dtw;  // these test the eSpeak NG + DTW aligner
    TakeHistory history;
    ASSERT_TRUE(history.push(take, makeSetAlignment(alignRecording(r.clip, take.transcript, o))));
    const std::size_t k = 3;
    const double fixedAt = take.alignment->phonemes[k].start + 0.025;
    ASSERT_TRUE(history.push(take, makeMoveBoundary(k, BoundaryCorrection::Edge::Start, fixedAt)));
    const std::string beforeRealign = takeToJson(take);
    ASSERT_TRUE(history.push(take, makeRealign(take, r.clip, o)));
    EXPECT_DOUBLE_EQ(take.alignment->phonemes[k].start, fixedAt);  // the fix holds
    ASSERT_EQ(take.corrections.size(), 1u);                        // and is kept
    EXPECT_EQ(history.undoName(), "Re-align around corrections");
    ASSERT_TRUE(history.undo(take));
    EXPECT_EQ(takeToJson(take), beforeRealign);
}

TEST(ForcedAlignment, AlignNamesItsStepAndAnEditedTranscriptIsAlignedAsOneStep) {
    SKIP_WITHOUT_ESPEAK();
    const Recording r = makeRecording("Good morning", "to you all.");
    Take take;
    take.recording = "line.wav";
    take.transcript = "";  // opened before the text was typed
    take.voice = "en";
    AlignOptions o;
    o.voice = "en";
    TakeHistory history;
    ASSERT_TRUE(
        history.push(take, makeAlignTranscript(take, "Good morning to you all.", r.clip, o)));
    EXPECT_EQ(take.transcript, "Good morning to you all.");
    ASSERT_TRUE(take.alignment);
    EXPECT_EQ(take.alignment->words.size(), 5u);
    EXPECT_EQ(history.undoName(), "Align");
    ASSERT_TRUE(history.push(take, makeMoveBoundary(3, BoundaryCorrection::Edge::Start,
                                                    take.alignment->phonemes[3].start + 0.02)));
    const std::string edited = takeToJson(take);
    // The transcript edited after the align: the corrections go with the old phonemes.
    ASSERT_TRUE(history.push(take, makeAlignTranscript(take, "Good morning to you.", r.clip, o)));
    EXPECT_EQ(take.transcript, "Good morning to you.");
    EXPECT_EQ(take.alignment->words.size(), 4u);
    EXPECT_TRUE(take.corrections.empty());
    EXPECT_EQ(history.undoName(), "Align the edited transcript");
    ASSERT_TRUE(history.undo(take));
    EXPECT_EQ(takeToJson(take), edited);
    // makeRealign's names say what it does.
    Take fresh;
    fresh.transcript = "Good morning to you all.";
    fresh.voice = "en";
    EXPECT_EQ(makeRealign(fresh, r.clip, o)->name(), "Align");
    fresh.alignment = take.alignment;
    EXPECT_EQ(makeRealign(fresh, r.clip, o)->name(), "Re-align");
}

TEST(ForcedAlignment, WordsESpeakReadsTogetherEachGetASpan) {
    // eSpeak reads "to be" as one word event ("to": t@bi), "be" gets none of its own.
    const std::string text = "I want to be there";
    const Synthesis plain = synthesize(text, SynthesisOptions{"en", 1.0, -1});
    ASSERT_LT(plain.words.size(), 5u) << "eSpeak gave every word an event: nothing to split";
    const Recording r = makeRecording("I want to be there", "for you.");
    AlignOptions o;
    o.voice = "en";
    o.aligner = AlignerKind::Dtw;  // these test the eSpeak NG + DTW aligner
    const std::string transcript = "I want to be there for you.";
    const Alignment a = alignRecording(r.clip, transcript, o);
    std::vector<std::string> words;
    for (const AlignedWord& w : a.words) {
        words.push_back(w.text);
        EXPECT_EQ(transcript.substr(w.textOffset, w.textLength), w.text);
    }
    EXPECT_EQ(words, (std::vector<std::string>{"I", "want", "to", "be", "there", "for", "you"}));
    // "to" and "be" split t@bi between them, in order, each its own span.
    ASSERT_EQ(a.words.size(), 7u);
    const AlignedWord &to = a.words[2], &be = a.words[3];
    EXPECT_LT(to.start, to.end);
    EXPECT_LT(be.start, be.end);
    EXPECT_LE(to.end, be.start + 1e-9);
    std::string toPhonemes, bePhonemes;
    for (const AlignedPhoneme& p : a.phonemes) {
        if (p.word == 2) toPhonemes += p.mnemonic;
        if (p.word == 3) bePhonemes += p.mnemonic;
    }
    EXPECT_EQ(toPhonemes, "t@");
    EXPECT_EQ(bePhonemes, "bi");
}

TEST(ForcedAlignment, ALetterLibrarySpeaksEachLetterInItsPhonemesTime) {
    // "мама" (4 letters) aligned as m A m a# (4 phonemes), "мыла" as 3.
    Alignment a;
    a.duration = 1.0;
    a.words = {{"мама", 0, 8, 0.10, 0.50, 1.0}, {"мыла", 9, 8, 0.50, 0.80, 1.0}};
    a.phonemes = {{"m", 0.10, 0.20, 0, 1, false}, {"A", 0.20, 0.35, 0, 1, false},
                  {"m", 0.35, 0.40, 0, 1, false}, {"a#", 0.40, 0.50, 0, 1, false},
                  {"m", 0.50, 0.60, 1, 1, false}, {"y", 0.60, 0.70, 1, 1, false},
                  {"la", 0.70, 0.80, 1, 1, false}};
    SpeechOptions options;
    options.restPadding = 0;
    const std::string text = "мама мыла";
    const Speech speech =
        speak(text, test::speechTestLibrary(), options, AlignedRecordingSource(a, text));
    const auto& sounds = speech.timeline.sounds();
    ASSERT_GE(sounds.size(), 9u);
    const int poses[] = {test::kM, test::kA, test::kM, test::kA};
    for (int j = 0; j < 4; ++j) {
        const TimedSound& s = sounds[std::size_t(1 + j)];
        EXPECT_EQ(s.sound.pose, poses[j]) << j;
        EXPECT_NEAR(s.start, a.phonemes[std::size_t(j)].start, 1e-9) << j;
        EXPECT_NEAR(s.end, a.phonemes[std::size_t(j)].end, 1e-9) << j;
        EXPECT_EQ(s.sound.phoneme, a.phonemes[std::size_t(j)].mnemonic) << j;
    }
    // "мыла": 4 letters on 3 phonemes (letter_phonemes.hpp): м on its m, not spread over
    // the word (before: 0.075 s each, the closure a quarter of the word wherever it fell).
    EXPECT_EQ(sounds[5].sound.pose, test::kM);
    EXPECT_NEAR(sounds[5].start, 0.50, 1e-9);
    EXPECT_NEAR(sounds[5].end, 0.60, 1e-9);
    EXPECT_EQ(sounds[5].sound.phoneme, "m");
}

TEST(ForcedAlignment, TheAlignedSourceSpeaksInTheRecordingsTime) {
    SKIP_WITHOUT_ESPEAK();
    const Recording r = makeRecording("Hello there", "my friend.");
    AlignOptions o;
    o.voice = "en";
    o.aligner = AlignerKind::Dtw;  // these test the eSpeak NG + DTW aligner
    const std::string text = "Hello there my friend.";
    const Alignment a = alignRecording(r.clip, text, o);
    PoseLibrary library = test::speechTestLibrary();
    library.espeak = EspeakSettings{"en", {}};
    for (const AlignedPhoneme& p : a.phonemes) library.espeak->phonemes[p.mnemonic] = "а";
    library.espeak->phonemes["m"] = "м";
    SpeechOptions options;
    options.restPadding = 0;
    const AlignedRecordingSource source(a, text);
    const Speech speech = speak(text, library, options, source);
    EXPECT_NEAR(speech.timeline.duration(), r.clip.duration(), 1e-6);
    // During the inserted pause the face is at rest (a Pause sound).
    const double mid = 0.5 * (r.pauseStart + r.pauseEnd);
    const TimedSound& s = speech.timeline.sounds()[speech.timeline.soundAt(mid)];
    EXPECT_EQ(s.sound.kind, Sound::Kind::Pause);
    // During the first word it is not.
    const double hello = 0.5 * (a.words[0].start + a.words[0].end);
    EXPECT_EQ(speech.timeline.sounds()[speech.timeline.soundAt(hello)].sound.pose, test::kA);
    // "my": its m is the м pose, where the alignment put it.
    for (const AlignedPhoneme& p : a.phonemes)
        if (p.mnemonic == "m" && p.end > p.start) {
            const double t = 0.5 * (p.start + p.end);
            EXPECT_EQ(speech.timeline.sounds()[speech.timeline.soundAt(t)].sound.pose, test::kM);
            // Labelled with its phoneme (the editor shows "m → м").
            EXPECT_EQ(speech.timeline.sounds()[speech.timeline.soundAt(t)].sound.phoneme, "m");
        }
    EXPECT_TRUE(speech.reports.empty());
}

}  // namespace
}  // namespace articula
