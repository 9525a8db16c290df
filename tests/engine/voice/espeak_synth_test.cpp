// The synthesiser against eSpeak NG's own command line: the same phonemes in the same order,
// times that tile the audio, offsets that point at the words.
#include "articula/voice/espeak_synth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "articula/io/utf8.hpp"

namespace articula {
namespace {

#define SKIP_WITHOUT_ESPEAK() \
    if (!espeakAvailable()) GTEST_SKIP() << kNoEspeakMessage

// `espeak-ng -v VOICE -q -x TEXT`: eSpeak's phoneme mnemonics as the CLI prints them.
std::string cliPhonemes(const std::string& voice, const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    quoted += "'";
    const std::string command = "espeak-ng -v " + voice + " -q -x " + quoted + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    std::string out;
    char buf[256];
    while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    const int status = pclose(pipe);
    if (status != 0)
        throw std::runtime_error("'" + command + "' failed (is the espeak-ng CLI installed? " +
                                 "scripts/install-deps test): " + out);
    return out;
}

// The CLI's text without what the events do not carry: stress marks (' ,), word spaces and
// line breaks, and the clause pauses (_:). A lone "_" is kept: "n_" is a phoneme (uk).
std::string withoutStressAndPauses(const std::string& cli) {
    return std::regex_replace(cli, std::regex("[',\\s]|_:"), "");
}

// The median pitch (Hz) over the loud 40 ms windows: the lag of the autocorrelation's peak
// between 80 and 400 Hz.
double medianPitch(const AudioClip& clip) {
    const auto window = static_cast<std::size_t>(0.04 * clip.sampleRate);
    const auto minLag = static_cast<std::size_t>(clip.sampleRate / 400);
    const auto maxLag = static_cast<std::size_t>(clip.sampleRate / 80);
    std::vector<double> pitches;
    for (std::size_t at = 0; at + window + maxLag < clip.samples.size(); at += window) {
        const float* x = clip.samples.data() + at;
        double energy = 0;
        for (std::size_t i = 0; i < window; ++i) energy += x[i] * x[i];
        if (energy / static_cast<double>(window) < 0.01 * 0.01) continue;
        std::size_t best = 0;
        double bestScore = 0;
        for (std::size_t lag = minLag; lag <= maxLag; ++lag) {
            double score = 0;
            for (std::size_t i = 0; i < window; ++i) score += x[i] * x[i + lag];
            if (score > bestScore) bestScore = score, best = lag;
        }
        if (best) pitches.push_back(clip.sampleRate / static_cast<double>(best));
    }
    if (pitches.empty()) return 0;
    std::nth_element(pitches.begin(), pitches.begin() + pitches.size() / 2, pitches.end());
    return pitches[pitches.size() / 2];
}

// Same phonemes at the same times: eSpeak's times jitter by a millisecond or two between
// runs (its noise sources are random), and after a female variant (en+f3, en+f4: the
// aligner's second reference) eSpeak NG 1.51 keeps something of it: the base voice's
// phonemes then start up to 12 ms off from a fresh process's (measured with the C API alone,
// outside articula). So times are compared within 15 ms; a rate that leaked would move them
// by hundreds.
void expectSameTiming(const Synthesis& a, const Synthesis& b) {
    ASSERT_EQ(a.phonemes.size(), b.phonemes.size());
    for (std::size_t i = 0; i < a.phonemes.size(); ++i) {
        EXPECT_EQ(a.phonemes[i].mnemonic, b.phonemes[i].mnemonic) << i;
        EXPECT_NEAR(a.phonemes[i].start, b.phonemes[i].start, 0.015) << i;
    }
    EXPECT_NEAR(a.audio.duration(), b.audio.duration(), 0.015);
}

bool isPause(const PhonemeEvent& p) {
    return p.mnemonic == "_" || p.mnemonic == "_:";
}

std::string eventPhonemes(const Synthesis& s) {
    std::string out;
    for (const PhonemeEvent& p : s.phonemes)
        if (!isPause(p)) out += p.mnemonic;
    return out;
}

struct Phrase {
    const char* voice;
    const char* text;
};
const Phrase kPhrases[] = {
    {"ru", "Съешь же ещё этих мягких французских булок, да выпей чаю."},
    {"ru", "Мама мыла раму. Папа, бабушка!"},
    {"uk", "Жебракують філософи при ґанку церкви в Гадячі, ще й шатро їхнє п'яне знаємо."},
    {"en", "The quick brown fox jumps over the lazy dog."},
    {"en+f3", "Pack my box with five dozen liquor jugs."},
};

TEST(EspeakSynth, AvailabilityMatchesTheBuild) {
    if (espeakAvailable()) {
        EXPECT_NO_THROW(synthesize("a", {"en"}));
    } else {
        try {
            synthesize("a", {"en"});
            FAIL() << "a build without eSpeak NG synthesised";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), kNoEspeakMessage);
        }
    }
}

TEST(EspeakSynth, PhonemesAreTheCommandLinesInOrder) {
    SKIP_WITHOUT_ESPEAK();
    for (const Phrase& phrase : kPhrases) {
        SCOPED_TRACE(std::string(phrase.voice) + ": " + phrase.text);
        const Synthesis s = synthesize(phrase.text, {phrase.voice});
        ASSERT_FALSE(s.phonemes.empty());
        EXPECT_EQ(eventPhonemes(s), withoutStressAndPauses(cliPhonemes(phrase.voice, phrase.text)));
    }
}

TEST(EspeakSynth, TimesTileTheAudio) {
    SKIP_WITHOUT_ESPEAK();
    for (const Phrase& phrase : kPhrases) {
        SCOPED_TRACE(phrase.text);
        const Synthesis s = synthesize(phrase.text, {phrase.voice});
        EXPECT_EQ(s.audio.sampleRate, 22050);
        ASSERT_GT(s.audio.duration(), 1.0);
        // The first phoneme starts after eSpeak's lead-in (11 ms for ru, 48 ms for en+f3).
        EXPECT_LT(s.phonemes.front().start, 0.1);
        for (std::size_t i = 0; i + 1 < s.phonemes.size(); ++i) {
            EXPECT_LE(s.phonemes[i].start, s.phonemes[i].end);
            EXPECT_EQ(s.phonemes[i].end, s.phonemes[i + 1].start) << i;
        }
        // eSpeak's positions are whole milliseconds of the audio it produced.
        EXPECT_EQ(s.phonemes.back().end, s.audio.duration());
        EXPECT_NEAR(s.phonemes.back().start, s.audio.duration(), 0.5);
        // The speech closes with eSpeak's end-of-clause pauses.
        EXPECT_EQ(s.phonemes.back().mnemonic, "_");
    }
}

TEST(EspeakSynth, WordsPointAtTheirBytes) {
    SKIP_WITHOUT_ESPEAK();
    const std::string text = "Съешь же ещё этих мягких французских булок, да выпей чаю.";
    const Synthesis s = synthesize(text, {"ru"});
    const char* expected[] = {"Съешь",       "же",    "ещё", "этих",  "мягких",
                              "французских", "булок", "да",  "выпей", "чаю"};
    ASSERT_EQ(s.words.size(), std::size(expected));
    for (std::size_t w = 0; w < s.words.size(); ++w) {
        EXPECT_EQ(text.substr(s.words[w].textOffset, s.words[w].textLength), expected[w]);
        EXPECT_LT(s.words[w].start, s.words[w].end);
        if (w > 0) {
            EXPECT_LE(s.words[w - 1].end, s.words[w].start);
        }
    }
    for (const PhonemeEvent& p : s.phonemes) {
        if (isPause(p)) {
            EXPECT_EQ(p.word, -1);
            continue;
        }
        ASSERT_GE(p.word, 0) << p.mnemonic;
        const WordEvent& word = s.words[static_cast<std::size_t>(p.word)];
        EXPECT_EQ(p.textOffset, word.textOffset);
        EXPECT_GE(p.start, word.start);
        EXPECT_LE(p.end, word.end);
    }
    // "булок," : its closing pause points at the comma after it.
    const auto comma = text.find(',');
    bool pauseAtComma = false;
    for (const PhonemeEvent& p : s.phonemes) pauseAtComma |= p.word == -1 && p.textOffset == comma;
    EXPECT_TRUE(pauseAtComma);
}

TEST(EspeakSynth, RateChangesSpeedAndVariantChangesVoice) {
    SKIP_WITHOUT_ESPEAK();
    const std::string text = "The quick brown fox jumps over the lazy dog.";
    const Synthesis normal = synthesize(text, {"en"});
    SynthesisOptions fast{"en"};
    fast.rate = 2.0;
    const Synthesis quick = synthesize(text, fast);
    EXPECT_EQ(eventPhonemes(quick), eventPhonemes(normal));
    EXPECT_LT(quick.audio.duration(), 0.7 * normal.audio.duration());
    const Synthesis female = synthesize(text, {"en+f3"});
    EXPECT_EQ(eventPhonemes(female), eventPhonemes(normal));
    EXPECT_GT(medianPitch(female.audio), 1.5 * medianPitch(normal.audio));
    // The same call again gives the same phonemes and times: the rate and the variant of the
    // calls before do not leak into it.
    const Synthesis again = synthesize(text, {"en"});
    expectSameTiming(again, normal);
}

TEST(EspeakSynth, BadInputIsRefusedClearly) {
    SKIP_WITHOUT_ESPEAK();
    try {
        synthesize("привет", {"no-such-voice"});
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "eSpeak NG has no voice 'no-such-voice'");
    }
    EXPECT_THROW(synthesize("ab\x80", {"ru"}), Utf8Error);
    EXPECT_THROW(synthesize(std::string("a\0b", 3), {"ru"}), std::invalid_argument);
    EXPECT_THROW(synthesize("a", {""}), std::invalid_argument);
    SynthesisOptions options{"ru"};
    options.rate = 3.0;
    EXPECT_THROW(synthesize("a", options), std::invalid_argument);
    options.rate = 1.0;
    options.pitch = 101;
    EXPECT_THROW(synthesize("a", options), std::invalid_argument);
    const Synthesis empty = synthesize("", {"ru"});
    EXPECT_EQ(eventPhonemes(empty), "");
}

TEST(EspeakSynth, ConcurrentCallsAreSerialised) {
    SKIP_WITHOUT_ESPEAK();
    const Synthesis ru = synthesize("Мама мыла раму.", {"ru"});
    const Synthesis en = synthesize("Hello world.", {"en"});
    Synthesis a, b;
    std::thread t1([&] { a = synthesize("Мама мыла раму.", {"ru"}); });
    std::thread t2([&] { b = synthesize("Hello world.", {"en"}); });
    t1.join();
    t2.join();
    expectSameTiming(a, ru);
    expectSameTiming(b, en);
}

}  // namespace
}  // namespace articula
