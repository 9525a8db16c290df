// The espeak sound source and the sync rule, measured on the track: sounds are eSpeak's
// phonemes with eSpeak's times, the audio lasts as long as the track, and every bilabial's
// pose is fully reached at the frames inside the interval where it is heard.
#include "articula/speech/espeak_phonemes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "articula/io/utf8.hpp"
#include "articula/speech/frame_sampler.hpp"
#include "articula/speech/pipeline.hpp"
#include "articula/voice/espeak_synth.hpp"
#include "speech_test_library.hpp"

namespace articula {
namespace {

#define SKIP_WITHOUT_ESPEAK() \
    if (!espeakAvailable()) GTEST_SKIP() << kNoEspeakMessage

const std::string kMama = "Мама мыла раму. Папа, бабушка!";

SpeechOptions espeakOptions() {
    SpeechOptions o;
    o.source = SoundSourceKind::Espeak;
    return o;
}

double weightOf(const std::vector<PoseWeight>& state, int pose) {
    for (const PoseWeight& w : state)
        if (w.pose == pose) return w.weight;
    return 0.0;
}

TEST(EspeakPhonemes, MapLookupStripsModifiersOneAtATime) {
    EspeakSettings s{"ru", {{"t;", "ть"}, {"t", "т"}, {"a", "а"}, {"@", "ə"}}};
    EXPECT_EQ(mappedPoseKey(s, "t;"), "ть");  // exact first
    EXPECT_EQ(mappedPoseKey(s, "t"), "т");
    EXPECT_EQ(mappedPoseKey(s, "a#"), "а");
    EXPECT_EQ(mappedPoseKey(s, "a:#"), "а");
    EXPECT_EQ(mappedPoseKey(s, "@-"), "ə");
    EXPECT_EQ(mappedPoseKey(s, "aI"), "");  // I is a letter, not a modifier
    EXPECT_EQ(mappedPoseKey(s, "d;"), "");
    EXPECT_TRUE(isBilabial("m"));
    EXPECT_TRUE(isBilabial("m;"));
    EXPECT_TRUE(isBilabial("p"));
    EXPECT_TRUE(isBilabial("b;"));
    EXPECT_FALSE(isBilabial("n"));
    EXPECT_FALSE(isBilabial("mj"));
}

TEST(EspeakPhonemes, SoundsAreTheEventsTilingTheAudio) {
    SKIP_WITHOUT_ESPEAK();
    const PoseLibrary lib = test::espeakTestLibrary();
    const SoundSequence seq =
        soundSource(SoundSourceKind::Espeak).sounds(kMama, lib, espeakOptions());
    ASSERT_TRUE(seq.audio);
    double total = 0;
    for (const Sound& s : seq.sounds) {
        EXPECT_GT(s.duration, 0);
        total += s.duration;
    }
    EXPECT_NEAR(total, seq.audio->duration(), 1e-9);

    // The same phonemes as eSpeak's events, at the same times (eSpeak's own jitter between
    // two runs is a millisecond or two): mapped ones as sounds, unmapped ones as reports.
    const Synthesis ref = synthesize(kMama, {"ru"});
    std::vector<std::string> spoken, unmapped, expectedSpoken, expectedUnmapped;
    std::vector<double> starts, expectedStarts;
    double t = 0;
    for (const Sound& s : seq.sounds) {
        if (s.kind == Sound::Kind::Letter) {
            spoken.push_back(s.phoneme);
            starts.push_back(t);
        }
        t += s.duration;
    }
    for (const TextReport& r : seq.reports) unmapped.push_back(r.text);
    for (const PhonemeEvent& p : ref.phonemes) {
        // Pauses, and modifier events (";") that lengthen the phoneme before them.
        if (p.mnemonic.find_first_not_of(";:#-_^!=~") == std::string::npos) continue;
        if (mappedPoseKey(*lib.espeak, p.mnemonic).empty()) {
            expectedUnmapped.push_back(p.mnemonic);
        } else if (p.end > p.start) {
            expectedSpoken.push_back(p.mnemonic);
            expectedStarts.push_back(p.start);
        }
    }
    EXPECT_EQ(spoken, expectedSpoken);
    EXPECT_EQ(unmapped, expectedUnmapped);
    ASSERT_EQ(starts.size(), expectedStarts.size());
    for (std::size_t i = 0; i < starts.size(); ++i)
        EXPECT_NEAR(starts[i], expectedStarts[i], 0.005) << spoken[i];
    // "m" "A" "m" "a#" ...: Мама begins the phrase (after eSpeak's lead-in, a pause when it
    // is not empty), with the bilabial as a closure.
    std::size_t k = 0;
    while (k < seq.sounds.size() && seq.sounds[k].kind == Sound::Kind::Pause) ++k;
    EXPECT_LE(k, 1u);
    ASSERT_GE(seq.sounds.size(), k + 2);
    EXPECT_EQ(seq.sounds[k].phoneme, "m");
    EXPECT_EQ(seq.sounds[k].key, "м");
    EXPECT_TRUE(seq.sounds[k].closure);
    EXPECT_EQ(seq.sounds[k].text, "Мама");
    EXPECT_EQ(seq.sounds[k].offset, 0u);
    EXPECT_EQ(seq.sounds[k + 1].key, "а");
    EXPECT_FALSE(seq.sounds[k + 1].closure);
}

TEST(EspeakPhonemes, UnmappedPhonemesAreReportedAtTheirWord) {
    SKIP_WITHOUT_ESPEAK();
    PoseLibrary lib = test::espeakTestLibrary();
    const auto word = kMama.find("бабушка");
    SoundSequence seq = soundSource(SoundSourceKind::Espeak).sounds(kMama, lib, espeakOptions());
    bool sh = false;
    for (const TextReport& r : seq.reports) {
        EXPECT_EQ(r.kind, TextReport::Kind::UnmappedPhoneme);
        EXPECT_FALSE(r.spokenAsFallback);
        if (r.text != "S") continue;
        sh = true;
        EXPECT_EQ(r.offset, word);
        EXPECT_EQ(r.length, std::string("бабушка").size());
        EXPECT_EQ(r.message, "byte " + std::to_string(word) +
                                 ": no pose for eSpeak phoneme 'S' in 'бабушка'; skipped (the "
                                 "shape before it is held)");
    }
    EXPECT_TRUE(sh) << "eSpeak's 'S' of бабушка is not in the test map";

    lib.unknown = UnknownPolicy::Fallback;
    lib.fallbackPose = "а";
    seq = soundSource(SoundSourceKind::Espeak).sounds(kMama, lib, espeakOptions());
    ASSERT_FALSE(seq.reports.empty());
    for (const TextReport& r : seq.reports) EXPECT_TRUE(r.spokenAsFallback);
    bool fallbackSound = false;
    for (const Sound& s : seq.sounds) fallbackSound |= s.phoneme == "S" && s.key == "а";
    EXPECT_TRUE(fallbackSound);
}

// An English word in Russian text: eSpeak switches voice with "(en)" and back with "(ru)"
// events. They are no sounds (no shape, no report), and the sounds still tile the audio.
TEST(EspeakPhonemes, LanguageSwitchesAreNeitherSoundsNorReports) {
    SKIP_WITHOUT_ESPEAK();
    const PoseLibrary lib = test::espeakTestLibrary();
    ASSERT_EQ(lib.espeak->phonemes.count("(en)"), 0u);
    const std::string text = "Мама Windows мама";
    const Synthesis ref = synthesize(text, {"ru"});
    int switches = 0;
    for (const PhonemeEvent& p : ref.phonemes) switches += p.mnemonic.front() == '(';
    ASSERT_GE(switches, 2) << "eSpeak no longer marks the English word";

    const SoundSequence seq =
        soundSource(SoundSourceKind::Espeak).sounds(text, lib, espeakOptions());
    ASSERT_TRUE(seq.audio);
    double total = 0;
    for (const Sound& s : seq.sounds) {
        EXPECT_TRUE(s.phoneme.empty() || s.phoneme.front() != '(') << s.phoneme;
        total += s.duration;
    }
    EXPECT_NEAR(total, seq.audio->duration(), 1e-9);
    for (const TextReport& r : seq.reports) EXPECT_NE(r.text.front(), '(') << r.message;
}

TEST(EspeakPhonemes, AudioLastsAsLongAsTheTrack) {
    SKIP_WITHOUT_ESPEAK();
    const PoseLibrary lib = test::espeakTestLibrary();
    SpeechOptions options = espeakOptions();
    options.restPadding = 0.25;
    const Speech speech = speak(kMama, lib, options);
    ASSERT_TRUE(speech.audio);
    const AudioClip& audio = *speech.audio;
    const double fps = 30;
    EXPECT_NEAR(audio.duration(), speech.timeline.duration(), 1.0 / audio.sampleRate);
    EXPECT_LE(std::abs(audio.duration() - speech.timeline.duration()), 1.0 / fps);
    // Silent over the opening padding; the voice starts within the first phoneme.
    const std::size_t lead = audio.sampleAt(0.25);
    for (std::size_t k = 0; k < lead; ++k) ASSERT_EQ(audio.samples[k], 0.0f) << k;
    std::size_t onset = 0;
    while (onset < audio.samples.size() && std::abs(audio.samples[onset]) < 0.02f) ++onset;
    const double onsetTime = static_cast<double>(onset) / audio.sampleRate;
    std::size_t k = 0;
    while (speech.timeline.sounds()[k].sound.kind != Sound::Kind::Letter) ++k;
    const TimedSound& first = speech.timeline.sounds()[k];
    EXPECT_EQ(first.sound.phoneme, "m");
    EXPECT_GE(onsetTime, first.start - 1.0 / fps);
    EXPECT_LE(onsetTime, first.end);
}

// The sync rule (docs/TRACKS.md): a closure's pose has weight 1 at every frame inside its
// interval (and phonemes of at least a frame have such a frame), and every other sound's
// pose is reached exactly inside its own interval.
void expectSyncRule(const std::string& text, const std::string& voice, BlendMode blend) {
    SCOPED_TRACE(text);
    PoseLibrary lib = test::espeakTestLibrary();
    lib.espeak->voice = voice;
    SpeechOptions options = espeakOptions();
    options.blend = blend;
    const Speech speech = speak(text, lib, options);
    const double fps = 30;
    const std::size_t frames = frameCount(speech.timeline.duration(), fps);
    std::size_t closures = 0, closedFrames = 0;
    for (const TimedSound& ts : speech.timeline.sounds()) {
        if (ts.sound.kind != Sound::Kind::Letter) continue;
        if (ts.sound.closure) {
            ++closures;
            std::size_t inside = 0;
            for (std::size_t k = 0; k < frames; ++k) {
                const double t = frameTime(k, fps);
                if (t < ts.start || t >= ts.end) continue;
                ++inside;
                EXPECT_EQ(weightOf(speech.timeline.stateAt(t), ts.target), 1.0)
                    << ts.sound.phoneme << " at frame " << k;
            }
            if (ts.end - ts.start >= 1.0 / fps) {
                EXPECT_GE(inside, 1u) << ts.sound.phoneme << " at " << ts.start;
            }
            closedFrames += inside;
        } else {
            const double reached = std::max(
                ts.start, (ts.start + ts.end) / 2 - speech.timeline.options().anticipation);
            EXPECT_LT(reached, ts.end);
            EXPECT_NEAR(weightOf(speech.timeline.stateAt(reached), ts.target), 1.0, 1e-12)
                << ts.sound.phoneme << " at " << reached;
        }
    }
    EXPECT_GE(closures, 3u);
    EXPECT_GE(closedFrames, closures);
}

TEST(EspeakPhonemes, BilabialsAreClosedAtTheFramesWhereTheyAreHeard) {
    SKIP_WITHOUT_ESPEAK();
    expectSyncRule(kMama, "ru", BlendMode::Linear);
    expectSyncRule(kMama, "ru", BlendMode::Eased);
    expectSyncRule("Pack my box with five dozen liquor jugs. Bob bumped a mop.", "en",
                   BlendMode::Linear);
}

TEST(EspeakPhonemes, TheCacheRelaysTheAudioWithTheTimeline) {
    SKIP_WITHOUT_ESPEAK();
    const PoseLibrary lib = test::espeakTestLibrary();
    SpeechCache cache;
    SpeechOptions options = espeakOptions();
    EXPECT_EQ(cache.update(kMama, lib, options), SpeechCache::Rebuilt::Sounds);
    const double before = cache.speech()->audio->duration();
    options.restPadding = 0.5;
    EXPECT_EQ(cache.update(kMama, lib, options), SpeechCache::Rebuilt::Timeline);
    EXPECT_EQ(cache.soundRuns(), 1u);
    const Speech& speech = *cache.speech();
    ASSERT_TRUE(speech.audio);
    EXPECT_NEAR(speech.audio->duration(), before + 0.6, 2.0 / speech.audio->sampleRate);
    EXPECT_NEAR(speech.audio->duration(), speech.timeline.duration(),
                1.0 / speech.audio->sampleRate);
    const double slower = speech.timeline.duration();
    options.rate = 1.5;  // eSpeak speaks faster: the source runs again
    EXPECT_EQ(cache.update(kMama, lib, options), SpeechCache::Rebuilt::Sounds);
    EXPECT_EQ(cache.soundRuns(), 2u);
    EXPECT_LT(cache.speech()->audio->duration(), slower - 0.3);
    EXPECT_NEAR(cache.speech()->audio->duration(), cache.speech()->timeline.duration(),
                1.0 / cache.speech()->audio->sampleRate);
}

TEST(EspeakPhonemes, LenientInputSpeaksBadBytesAsAWordBreak) {
    SKIP_WITHOUT_ESPEAK();
    const PoseLibrary lib = test::espeakTestLibrary();
    SpeechOptions options = espeakOptions();
    EXPECT_THROW(speak("мама\xff мыла", lib, options), Utf8Error);
    options.lenient = true;
    const Speech speech = speak("мама\xff мыла", lib, options);
    ASSERT_FALSE(speech.reports.empty());
    EXPECT_EQ(speech.reports[0].kind, TextReport::Kind::InvalidUtf8);
    EXPECT_EQ(speech.reports[0].offset, 8u);
    std::size_t m = 0;
    for (const TimedSound& ts : speech.timeline.sounds()) m += ts.sound.phoneme == "m";
    EXPECT_EQ(m, 3u);
}

TEST(EspeakPhonemes, RefusesWhatItCannotSpeak) {
    PoseLibrary lib = test::espeakTestLibrary();
    SpeechOptions options = espeakOptions();
    if (!espeakAvailable()) {
        try {
            speak("мама", lib, options);
            FAIL() << "spoke without eSpeak NG";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), kNoEspeakMessage);
        }
        return;
    }
    options.wordPause = 0.1;
    EXPECT_THROW(speak("мама", lib, options), std::invalid_argument);
    options.wordPause.reset();
    options.rate = 5;
    EXPECT_THROW(speak("мама", lib, options), std::invalid_argument);
    options.rate = 1;
    lib.espeak->voice = "no-such-voice";
    EXPECT_THROW(speak("мама", lib, options), std::runtime_error);
    lib.espeak.reset();
    EXPECT_THROW(speak("мама", lib, options), std::invalid_argument);
}

}  // namespace
}  // namespace articula
