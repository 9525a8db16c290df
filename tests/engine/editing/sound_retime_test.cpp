// Dragging a sound's end on the timeline (sound_retime.hpp) is an undoable library edit.
#include "articula/editing/sound_retime.hpp"

#include <gtest/gtest.h>

#include "articula/editing/undo_stack.hpp"
#include "articula/speech/text_to_sounds.hpp"
#include "editing_test_library.hpp"

namespace articula {
namespace {

Timeline timelineOf(const PoseLibrary& lib, const std::string& text, double rate = 1.0) {
    TextOptions o;
    o.rate = rate;
    return Timeline(lib, textToSounds(text, lib, o).sounds);
}

TEST(SoundRetime, LetterSetsItsPoseDurationEverywhereAndUndoes) {
    PoseLibrary lib = testing::editingTestLibrary();  // а: default 0.2 s
    const PoseLibrary before = lib;
    const Timeline t = timelineOf(lib, "аоа");  // rest а о а rest
    ASSERT_EQ(t.sounds().size(), 5u);
    ASSERT_EQ(t.sounds()[1].sound.key, "а");
    Retime r = retimeSound(lib, t, 1, t.sounds()[1].start + 0.35);
    ASSERT_TRUE(r.command) << r.whyNot;
    EXPECT_EQ(r.target, "а");
    EXPECT_NEAR(r.seconds, 0.35, 1e-12);
    UndoStack stack;
    ASSERT_TRUE(stack.push(lib, std::move(r.command)));
    ASSERT_TRUE(lib.findPose("а")->duration.has_value());
    EXPECT_NEAR(*lib.findPose("а")->duration, 0.35, 1e-12);
    const Timeline after = timelineOf(lib, "аоа");
    EXPECT_NEAR(after.sounds()[1].end - after.sounds()[1].start, 0.35, 1e-9);
    EXPECT_NEAR(after.sounds()[3].end - after.sounds()[3].start, 0.35, 1e-9)
        << "every occurrence of the letter";
    ASSERT_TRUE(stack.undo(lib));
    testing::expectSameLibrary(lib, before);
}

TEST(SoundRetime, RateAndClamping) {
    const PoseLibrary lib = testing::editingTestLibrary();
    const Timeline fast = timelineOf(lib, "а", 2.0);  // а lasts 0.1 s on the timeline
    const TimedSound& a = fast.sounds()[1];
    Retime r = retimeSound(lib, fast, 1, a.start + 0.15, 2.0);
    EXPECT_NEAR(r.seconds, 0.3, 1e-12) << "a timeline length times the rate";
    r = retimeSound(lib, fast, 1, a.start - 1.0, 2.0);
    EXPECT_EQ(r.seconds, kMinRetimedDuration);
    r = retimeSound(lib, fast, 1, a.start + 1000.0, 2.0);
    EXPECT_EQ(r.seconds, kMaxRetimedDuration);
    EXPECT_TRUE(r.command);
}

TEST(SoundRetime, PausesSetTheLibraryPauseOfTheirKind) {
    PoseLibrary lib = testing::editingTestLibrary();
    for (const auto& [text, kind] :
         {std::pair{"а о", "word pause"}, std::pair{"а, о", "comma pause"},
          std::pair{"а. о", "sentence pause"}}) {
        const Timeline t = timelineOf(lib, text);
        ASSERT_EQ(t.sounds()[2].sound.kind, Sound::Kind::Pause) << text;
        Retime r = retimeSound(lib, t, 2, t.sounds()[2].start + 0.5);
        ASSERT_TRUE(r.command) << text;
        EXPECT_EQ(r.target, kind);
        PoseLibrary edited = lib;
        UndoStack stack;
        ASSERT_TRUE(stack.push(edited, std::move(r.command)));
        const double expectedWord = std::string(kind) == "word pause" ? 0.5 : lib.pauses.word;
        const double expectedComma = std::string(kind) == "comma pause" ? 0.5 : lib.pauses.comma;
        const double expectedSentence =
            std::string(kind) == "sentence pause" ? 0.5 : lib.pauses.sentence;
        EXPECT_DOUBLE_EQ(edited.pauses.word, expectedWord) << text;
        EXPECT_DOUBLE_EQ(edited.pauses.comma, expectedComma) << text;
        EXPECT_DOUBLE_EQ(edited.pauses.sentence, expectedSentence) << text;
    }
    EXPECT_EQ(pauseKindOf(" "), PauseKind::Word);
    EXPECT_EQ(pauseKindOf(" — "), PauseKind::Comma);
    EXPECT_EQ(pauseKindOf("; "), PauseKind::Comma);
    EXPECT_EQ(pauseKindOf(", … "), PauseKind::Sentence);
    EXPECT_EQ(pauseKindOf("?!"), PauseKind::Sentence);
}

TEST(SoundRetime, RefusesTheRestPaddingAndBadIndices) {
    const PoseLibrary lib = testing::editingTestLibrary();
    const Timeline t = timelineOf(lib, "а");
    Retime r = retimeSound(lib, t, 0, 0.5);
    EXPECT_FALSE(r.command);
    EXPECT_NE(r.whyNot.find("rest"), std::string::npos) << r.whyNot;
    r = retimeSound(lib, t, 3, 0.5);
    EXPECT_FALSE(r.command);
    EXPECT_FALSE(r.whyNot.empty());
    r = retimeSound(lib, t, 1, 0.5, 0.0);
    EXPECT_FALSE(r.command);
}

}  // namespace
}  // namespace articula
