// Takes: JSON round trip, located errors, undoable boundary edits.
#include "articula/align/take.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "articula/align/take_commands.hpp"

namespace articula {
namespace {

Take sampleTake() {
    Take t;
    t.recording = "line.wav";
    t.transcript = "hi you";
    t.voice = "en";
    Alignment a;
    a.duration = 2.0;
    a.words = {{"hi", 0, 2, 0.30, 0.60, 0.9}, {"you", 3, 3, 0.80, 1.30, 0.4}};
    a.phonemes = {{"h", 0.30, 0.40, 0, 0.9, false},
                  {"aI", 0.40, 0.60, 0, 0.95, false},
                  {"j", 0.80, 0.95, 1, 0.4, true},
                  {"u:", 0.95, 1.30, 1, 0.8, false}};
    a.pauses = {{0.0, 0.30}, {0.60, 0.80}, {1.30, 2.0}};
    a.lowConfidenceSpans = {{0.80, 0.95}};
    t.alignment = a;
    t.corrections = {{2, BoundaryCorrection::Edge::Start, 0.80}};
    return t;
}

TEST(Take, RoundTripsThroughAFile) {
    const Take t = sampleTake();
    const auto path = std::filesystem::temp_directory_path() /
                      ("articula_take_" + std::to_string(::getpid()) + ".take.json");
    writeTake(path.string(), t);
    const Take back = readTake(path.string());
    EXPECT_EQ(takeToJson(back), takeToJson(t));
    EXPECT_EQ(back.recording, "line.wav");
    ASSERT_TRUE(back.alignment);
    EXPECT_EQ(back.alignment->phonemes.size(), 4u);
    EXPECT_EQ(back.alignment->words[1].text, "you");
    EXPECT_EQ(back.corrections, t.corrections);
    EXPECT_EQ(recordingPath(path.string(), back), (path.parent_path() / "line.wav").string());
    std::filesystem::remove(path);
}

std::string errorOf(const std::string& json) {
    try {
        parseTake(json, "t.take.json");
    } catch (const TakeError& e) {
        return e.what();
    }
    return "";
}

TEST(Take, ErrorsAreLocated) {
    std::string json = takeToJson(sampleTake());
    EXPECT_EQ(errorOf("{"), errorOf("{"));
    EXPECT_NE(errorOf("{").find("t.take.json:1:"), std::string::npos) << errorOf("{");
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = json;
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return s.replace(at, from.size(), to);
    };
    EXPECT_NE(errorOf(replaced("\"start\": 0.4,", "\"start\": \"x\","))
                  .find("t.take.json: /alignment/phonemes/1/start: must be a number"),
              std::string::npos);
    // Out of time order.
    EXPECT_NE(errorOf(replaced("\"start\": 0.95,", "\"start\": 0.5,"))
                  .find("/alignment/phonemes/3: must start at or after"),
              std::string::npos)
        << errorOf(replaced("\"start\": 0.95,", "\"start\": 0.5,"));
    // A word whose bytes are not the transcript's.
    EXPECT_NE(
        errorOf(replaced("\"text\": \"you\"", "\"text\": \"yoo\"")).find("/alignment/words/1/text"),
        std::string::npos);
    EXPECT_NE(
        errorOf(replaced("\"phoneme\": 2,", "\"phoneme\": 7,")).find("/corrections/0/phoneme"),
        std::string::npos);
    EXPECT_NE(errorOf(replaced("\"voice\": \"en\"", "\"voise\": \"en\"")).find("did you mean"),
              std::string::npos);
    EXPECT_EQ(errorOf(json), "");
}

TEST(TakeCommands, MoveBoundaryUndoRedoAndDragMerging) {
    Take t = sampleTake();
    const std::string before = takeToJson(t);
    TakeHistory h;
    h.beginGroup("Move boundary");
    for (double x : {0.42, 0.45, 0.50})
        ASSERT_TRUE(h.push(t, makeMoveBoundary(1, BoundaryCorrection::Edge::Start, x)));
    EXPECT_TRUE(h.endGroup());
    EXPECT_DOUBLE_EQ(t.alignment->phonemes[1].start, 0.50);
    EXPECT_DOUBLE_EQ(t.alignment->phonemes[0].end, 0.50);  // the touching edge moved along
    EXPECT_EQ(t.corrections.size(), 2u);
    const std::string after = takeToJson(t);
    EXPECT_TRUE(h.isDirty());
    ASSERT_TRUE(h.undo(t));
    EXPECT_EQ(takeToJson(t), before);  // one step undoes the whole drag
    EXPECT_FALSE(h.isDirty());
    ASSERT_TRUE(h.redo(t));
    EXPECT_EQ(takeToJson(t), after);
    // Clamped to the neighbours: a start cannot pass the previous phoneme's start.
    ASSERT_TRUE(h.push(t, makeMoveBoundary(1, BoundaryCorrection::Edge::Start, 0.1)));
    EXPECT_DOUBLE_EQ(t.alignment->phonemes[1].start, 0.30);
    // A word's end is its last phoneme's end; the words' spans follow.
    ASSERT_TRUE(h.push(t, makeMoveWordBoundary(1, BoundaryCorrection::Edge::End, 1.5)));
    EXPECT_DOUBLE_EQ(t.alignment->phonemes[3].end, 1.5);
    EXPECT_DOUBLE_EQ(t.alignment->words[1].end, 1.5);
    std::string why;
    EXPECT_FALSE(h.push(t, makeMoveBoundary(9, BoundaryCorrection::Edge::Start, 1.0), &why));
    EXPECT_EQ(why, "The take has no phoneme 9.");
    while (h.undo(t)) {
    }
    EXPECT_EQ(takeToJson(t), before);
}

// "hi you" with no pause between the words: "you" starts where "hi" ends (0.60).
Take touchingWords() {
    Take t = sampleTake();
    t.alignment->phonemes[2].start = 0.60;
    t.alignment->words[1].start = 0.60;
    t.alignment->pauses = {{0.0, 0.30}, {1.30, 2.0}};
    t.corrections.clear();
    return t;
}

TEST(TakeCommands, AWordDragScalesItsPhonemesAndTheTouchingNeighbour) {
    Take t = touchingWords();
    const std::string before = takeToJson(t);
    TakeHistory h;
    h.beginGroup("Move word boundary");
    for (double x : {0.62, 0.66, 0.70})
        ASSERT_TRUE(h.push(t, makeMoveWordBoundary(1, BoundaryCorrection::Edge::Start, x)));
    EXPECT_TRUE(h.endGroup());
    const auto& p = t.alignment->phonemes;
    // "hi" [0.30, 0.60] -> [0.30, 0.70]: h keeps a third of it.
    EXPECT_DOUBLE_EQ(p[0].start, 0.30);
    EXPECT_NEAR(p[0].end, 0.30 + 0.40 / 3.0, 1e-12);
    EXPECT_NEAR(p[1].start, p[0].end, 1e-12);
    EXPECT_NEAR(p[1].end, 0.70, 1e-12);
    // "you" [0.60, 1.30] -> [0.70, 1.30]: j kept half of it (0.35 of 0.70).
    EXPECT_NEAR(p[2].start, 0.70, 1e-12);
    EXPECT_NEAR(p[2].end, 1.00, 1e-12);
    EXPECT_NEAR(p[3].start, 1.00, 1e-12);
    EXPECT_DOUBLE_EQ(p[3].end, 1.30);
    EXPECT_NEAR(t.alignment->words[0].end, 0.70, 1e-12);
    EXPECT_NEAR(t.alignment->words[1].start, 0.70, 1e-12);
    // One correction, the word's first phoneme's start: an anchor for re-align.
    ASSERT_EQ(t.corrections.size(), 1u);
    EXPECT_EQ(t.corrections[0].phoneme, 2u);
    EXPECT_EQ(t.corrections[0].edge, BoundaryCorrection::Edge::Start);
    EXPECT_NEAR(t.corrections[0].time, 0.70, 1e-12);
    ASSERT_EQ(anchorsOf(t.corrections).size(), 1u);
    EXPECT_NEAR(anchorsOf(t.corrections)[0].time, 0.70, 1e-12);
    EXPECT_EQ(h.undoName(), "Move word boundary");
    ASSERT_TRUE(h.undo(t));
    EXPECT_EQ(takeToJson(t), before);  // one step undoes the whole drag
    EXPECT_FALSE(h.canUndo());
    // Clamped to the neighbour's far edge (its start), and to the word's own end.
    ASSERT_TRUE(h.push(t, makeMoveWordBoundary(1, BoundaryCorrection::Edge::Start, 0.1)));
    EXPECT_DOUBLE_EQ(t.alignment->phonemes[2].start, 0.30);
    EXPECT_DOUBLE_EQ(t.alignment->phonemes[0].start, 0.30);
    ASSERT_TRUE(h.push(t, makeMoveWordBoundary(0, BoundaryCorrection::Edge::End, 9.0)));
    EXPECT_DOUBLE_EQ(t.alignment->phonemes[1].end, 1.30);
    // A corrected phoneme inside a rescaled word keeps its correction on its new time.
    Take c = touchingWords();
    TakeHistory hc;
    ASSERT_TRUE(hc.push(c, makeMoveBoundary(3, BoundaryCorrection::Edge::Start, 1.10)));
    ASSERT_TRUE(hc.push(c, makeMoveWordBoundary(1, BoundaryCorrection::Edge::End, 1.50)));
    ASSERT_EQ(c.corrections.size(), 2u);
    EXPECT_NEAR(c.corrections[0].time, c.alignment->phonemes[3].start, 1e-12);
    EXPECT_NEAR(c.alignment->phonemes[3].start, 0.60 + 0.50 / 0.70 * 0.90, 1e-12);
    std::string why;
    EXPECT_FALSE(hc.push(c, makeMoveWordBoundary(5, BoundaryCorrection::Edge::End, 1.0), &why));
    EXPECT_EQ(why, "The take has no word 5.");
}

TEST(TakeCommands, AWordDragAcrossAPauseMovesOnlyThePause) {
    Take t = sampleTake();
    TakeHistory h;
    ASSERT_TRUE(h.push(t, makeMoveWordBoundary(1, BoundaryCorrection::Edge::Start, 0.70)));
    const auto& p = t.alignment->phonemes;
    EXPECT_DOUBLE_EQ(p[1].end, 0.60);  // "hi" stays
    EXPECT_NEAR(p[2].start, 0.70, 1e-12);
    EXPECT_NEAR(p[2].end, 0.70 + 0.15 / 0.50 * 0.60, 1e-12);
    // Not past the previous phoneme's end.
    ASSERT_TRUE(h.push(t, makeMoveWordBoundary(1, BoundaryCorrection::Edge::Start, 0.2)));
    EXPECT_DOUBLE_EQ(p[2].start, 0.60);
    EXPECT_DOUBLE_EQ(p[1].end, 0.60);
}

TEST(TakeCommands, ARestoredTakeIsUnsavedUntilSaved) {
    TakeHistory h;
    EXPECT_FALSE(h.isDirty());
    h.markUnsaved();
    EXPECT_TRUE(h.isDirty());
    h.markSaved();
    EXPECT_FALSE(h.isDirty());
}

TEST(TakeCommands, CancellingAGroupLeavesNoStep) {
    Take t = sampleTake();
    const std::string before = takeToJson(t);
    TakeHistory h;
    h.beginGroup("Move boundary");
    ASSERT_TRUE(h.push(t, makeMoveBoundary(1, BoundaryCorrection::Edge::Start, 0.5)));
    ASSERT_TRUE(h.push(t, makeMoveWordBoundary(0, BoundaryCorrection::Edge::End, 0.7)));
    h.cancelGroup(t);
    EXPECT_EQ(takeToJson(t), before);
    EXPECT_FALSE(h.inGroup());
    EXPECT_FALSE(h.canUndo());
    EXPECT_FALSE(h.isDirty());
}

}  // namespace
}  // namespace articula
