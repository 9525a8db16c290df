// speak() is the recipe the callers used to write by hand (text -> sounds -> timeline), and
// the SpeechCache redoes only what an edit changed: a muscle edit (the editor's sigma drag)
// never re-runs the sound source.
#include "articula/speech/pipeline.hpp"

#include <gtest/gtest.h>

#include "articula/io/utf8.hpp"
#include "speech_test_library.hpp"

namespace articula {
namespace {

using test::speechTestLibrary;
using Rebuilt = SpeechCache::Rebuilt;

void expectSameTimeline(const Timeline& a, const Timeline& b) {
    ASSERT_EQ(a.sounds().size(), b.sounds().size());
    for (std::size_t k = 0; k < a.sounds().size(); ++k) {
        EXPECT_EQ(a.sounds()[k].sound.key, b.sounds()[k].sound.key);
        EXPECT_EQ(a.sounds()[k].sound.offset, b.sounds()[k].sound.offset);
        EXPECT_EQ(a.sounds()[k].start, b.sounds()[k].start);
        EXPECT_EQ(a.sounds()[k].end, b.sounds()[k].end);
        EXPECT_EQ(a.sounds()[k].target, b.sounds()[k].target);
    }
    EXPECT_EQ(a.blend(), b.blend());
}

TEST(Speak, IsTextToSoundsThenTheTimelineWithTheSameOptions) {
    const PoseLibrary lib = speechTestLibrary();
    SpeechOptions o;
    o.rate = 1.5;
    o.commaPause = 0.4;
    o.restPadding = 0.1;
    o.blend = BlendMode::Dominance;
    const std::string text = "мама, 7 мыла";
    const Speech speech = speak(text, lib, o);

    TextOptions t;
    t.rate = 1.5;
    t.commaPause = 0.4;
    const SoundSequence seq = textToSounds(text, lib, t);
    TimelineOptions tl;
    tl.restPadding = 0.1;
    tl.blend = BlendMode::Dominance;
    expectSameTimeline(speech.timeline, Timeline(lib, seq.sounds, tl));
    ASSERT_EQ(speech.reports.size(), 1u);  // the 7, with its byte offset
    EXPECT_EQ(speech.reports[0].offset, text.find('7'));
}

TEST(Speak, PlacesEachReportAtItsLineAndColumn) {
    const PoseLibrary lib = speechTestLibrary();
    const std::string text = "мама\nа hм";
    const Speech speech = speak(text, lib);
    ASSERT_EQ(speech.reports.size(), 1u);
    EXPECT_EQ(speech.reports[0].line, 2u);
    EXPECT_EQ(speech.reports[0].column, 3u);  // in characters, not bytes
    EXPECT_EQ(placedMessage(speech.reports[0]),
              "2:3: byte 12: no pose for 'h' (U+0068) in 'hм'; skipped");
    SpeechCache cache;
    cache.update(text, lib, {});
    ASSERT_EQ(cache.speech()->reports.size(), 1u);
    EXPECT_EQ(placedMessage(cache.speech()->reports[0]), placedMessage(speech.reports[0]));
    TextReport unplaced;
    unplaced.message = "byte 0: x";
    EXPECT_EQ(placedMessage(unplaced), "byte 0: x");
}

TEST(Speak, DecodesStrictlyUnlessTheOptionsSayLenient) {
    const PoseLibrary lib = speechTestLibrary();
    const std::string bad = "ма\x80ма";
    try {
        speak(bad, lib);
        FAIL() << "ill-formed UTF-8 was accepted by default";
    } catch (const Utf8Error& e) {
        EXPECT_EQ(e.offset(), 4u);
    }
    SpeechOptions lenient;
    lenient.lenient = true;
    const Speech speech = speak(bad, lib, lenient);
    ASSERT_EQ(speech.reports.size(), 1u);
    EXPECT_EQ(speech.reports[0].kind, TextReport::Kind::InvalidUtf8);
}

TEST(SpeechCache, AMuscleEditKeepsTheSoundsAndTheTimeline) {
    PoseLibrary lib = speechTestLibrary();
    lib.head = makeDefaultHead();
    SpeechCache cache;
    EXPECT_EQ(cache.speech(), nullptr);
    EXPECT_EQ(cache.update("мама мыла", lib, {}), Rebuilt::Sounds);
    ASSERT_NE(cache.speech(), nullptr);
    EXPECT_EQ(cache.soundRuns(), 1u);
    const Timeline before = cache.speech()->timeline;

    // A sigma drag: every frame a new library, the same sounds.
    for (int frame = 0; frame < 20; ++frame) {
        lib.muscles[0].sigma = 1.0 + 0.05 * frame;
        EXPECT_EQ(cache.update("мама мыла", lib, {}), Rebuilt::Nothing);
    }
    // Amplitudes in a pose and the head are not read either.
    lib.poses[1].muscles["jaw"].beta0 = 0.3;
    lib.head.rest[0].r += 0.01;
    EXPECT_EQ(cache.update("мама мыла", lib, {}), Rebuilt::Nothing);
    EXPECT_EQ(cache.soundRuns(), 1u);
    expectSameTimeline(cache.speech()->timeline, before);
}

TEST(SpeechCache, RedoesOnlyTheStageAnEditReaches) {
    PoseLibrary lib = speechTestLibrary();
    SpeechCache cache;
    cache.update("мама", lib, {});
    // What only the timeline reads: the blend, the padding, a pose's min_hold.
    SpeechOptions dominance;
    dominance.blend = BlendMode::Dominance;
    EXPECT_EQ(cache.update("мама", lib, dominance), Rebuilt::Timeline);
    EXPECT_EQ(cache.speech()->timeline.blend(), BlendMode::Dominance);
    lib.poses[1].minHold = 0.5;
    EXPECT_EQ(cache.update("мама", lib, dominance), Rebuilt::Timeline);
    expectSameTimeline(cache.speech()->timeline, speak("мама", lib, dominance).timeline);
    EXPECT_EQ(cache.soundRuns(), 1u);

    // What the letter rules read: the text, the rate, a pose's duration, an alias.
    EXPECT_EQ(cache.update("мыла", lib, dominance), Rebuilt::Sounds);
    dominance.rate = 2;
    EXPECT_EQ(cache.update("мыла", lib, dominance), Rebuilt::Sounds);
    lib.poses[2].duration = 0.3;
    EXPECT_EQ(cache.update("мыла", lib, dominance), Rebuilt::Sounds);
    lib.aliases["ю"] = "у";
    EXPECT_EQ(cache.update("мыла", lib, dominance), Rebuilt::Sounds);
    EXPECT_EQ(cache.soundRuns(), 5u);
    expectSameTimeline(cache.speech()->timeline, speak("мыла", lib, dominance).timeline);
}

TEST(SpeechCache, AFailureEmptiesTheCacheAndTheNextUpdateStartsOver) {
    PoseLibrary lib = speechTestLibrary();
    SpeechCache cache;
    cache.update("мама", lib, {});
    PoseLibrary broken = lib;
    broken.defaultDuration = 0;
    EXPECT_THROW(cache.update("мама", broken, {}), std::invalid_argument);
    EXPECT_EQ(cache.speech(), nullptr);
    EXPECT_EQ(cache.update("мама", lib, {}), Rebuilt::Sounds);
    ASSERT_NE(cache.speech(), nullptr);
}

}  // namespace
}  // namespace articula
