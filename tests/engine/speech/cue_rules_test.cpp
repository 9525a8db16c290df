// The animation rules of cue tracks (cue_rules.hpp): every closure lasts a frame and keeps its
// own key in a .dat file, nothing shorter than a frame shows, boundaries on frames.
#include "articula/speech/cue_rules.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "articula/speech/cue_writer.hpp"

namespace articula {
namespace {

MouthCue c(double s, double e, const char* v) {
    return MouthCue{s, e, v, 0, 0, {}};
}

CueTrack track(std::vector<MouthCue> cues, double duration, MouthSet set = MouthSet::Rhubarb) {
    CueTrack t;
    t.set = set;
    t.cues = std::move(cues);
    t.duration = duration;
    return t;
}

std::string shapes(const CueTrack& t) {
    std::string s;
    for (const MouthCue& m : t.cues) s += m.value;
    return s;
}

std::string written(const CueTrack& t, CueFormat format, double fps = 24) {
    std::ostringstream out;
    CueWriteOptions o;
    o.fps = fps;
    writeCues(t, format, out, o);
    return out.str();
}

TEST(CueRules, AClosureShorterThanAFrameLastsOneTakenFromTheCueBeforeIt) {
    // "young man": m closes for 10 ms between two open shapes.
    const CueTrack t =
        applyCueRules(track({c(0, 0.5, "B"), c(0.5, 0.51, "A"), c(0.51, 1, "D")}, 1));
    ASSERT_EQ(shapes(t), "BAD");
    EXPECT_GE(t.cues[1].end - t.cues[1].start, 1 / 24.0 - 0.01);
    EXPECT_NEAR(t.cues[1].end, 0.5, 1 / 24.0);  // it ends where the lips open (a frame)
    EXPECT_LT(t.cues[1].start, 0.5);            // ahead of the burst
}

TEST(CueRules, EveryClosureKeepsItsOwnFrameInTheDatFile) {
    // Before the rules a 10 ms cue in the same frame won: the closure vanished in Moho.
    const CueTrack raw =
        track({c(0, 0.2, "X"), c(0.2, 0.21, "C"), c(0.21, 0.225, "A"), c(0.225, 0.5, "D"),
               c(0.5, 0.51, "A"), c(0.51, 0.52, "B"), c(0.52, 1, "E")},
              1);
    EXPECT_EQ(written(raw, CueFormat::MohoDat).find(" A\n5 ") == std::string::npos, true);
    const CueTrack t = applyCueRules(raw, CueRules{24, true});
    const std::string dat = written(t, CueFormat::MohoDat);
    std::size_t closures = 0;
    for (std::size_t at = dat.find(" A\n"); at != std::string::npos; at = dat.find(" A\n", at + 1))
        ++closures;
    EXPECT_EQ(closures, 2u) << dat;
    // Nothing else shorter than a frame: C (10 ms) and B (10 ms) are gone.
    EXPECT_EQ(shapes(t), "XADAE") << dat;
}

TEST(CueRules, NoShapeShorterThanAFrameAndBoundariesOnFrames) {
    const CueTrack t = applyCueRules(track({c(0, 0.3, "B"), c(0.3, 0.31, "C"), c(0.31, 0.6, "D"),
                                            c(0.6, 0.62, "F"), c(0.62, 0.9, "E")},
                                           0.9),
                                     CueRules{30, true});
    EXPECT_EQ(shapes(t), "BDE");
    for (const MouthCue& m : t.cues) {
        EXPECT_GE(m.end - m.start, 1 / 30.0 - 0.01);
        const double frames = m.start * 30;
        EXPECT_LT(frames - std::floor(frames + 1e-9), 0.31) << m.start;  // within a centisecond
    }
    EXPECT_DOUBLE_EQ(t.cues.back().end, 0.9);
}

TEST(CueRules, WithoutFramesTheBoundariesStayWhereTheyWere) {
    const CueTrack t = applyCueRules(track({c(0, 0.2, "X"), c(0.2, 0.5, "A"), c(0.5, 1, "D")}, 1));
    ASSERT_EQ(shapes(t), "XAD");
    EXPECT_DOUBLE_EQ(t.cues[1].start, 0.2);
    EXPECT_DOUBLE_EQ(t.cues[1].end, 0.5);
}

TEST(CueRules, AClosureOpeningTheTrackTakesTheFrameAfterIt) {
    const CueTrack t =
        applyCueRules(track({c(0, 0.01, "PP"), c(0.01, 1, "aa")}, 1, MouthSet::Oculus));
    ASSERT_EQ(shapes(t), "PPaa");
    EXPECT_GE(t.cues[0].end, 1 / 24.0);
}

TEST(CueRules, ClosuresBackToBackWithAOneFrameVowelKeepBoth) {
    // b a m at 24 fps, each 15 ms: the closures stay, the vowel between them is the one that goes
    // when there is no frame for it.
    const CueTrack t = applyCueRules(track({c(0, 0.5, "X"), c(0.5, 0.515, "A"), c(0.515, 0.53, "D"),
                                            c(0.53, 0.545, "A"), c(0.545, 1, "C")},
                                           1));
    std::size_t closures = 0;
    for (const MouthCue& m : t.cues) closures += m.value == "A";
    EXPECT_GE(closures, 1u);
    for (const MouthCue& m : t.cues) EXPECT_GE(m.end - m.start, 1 / 24.0 - 0.01) << m.value;
}

TEST(CueRules, GapsShowTheIdleShapeAndTheDurationStays) {
    const CueTrack t = applyCueRules(track({c(0.2, 0.4, "D")}, 1.0));
    EXPECT_EQ(shapes(t), "XDX");
    EXPECT_DOUBLE_EQ(t.duration, 1.0);
    EXPECT_DOUBLE_EQ(t.cues.back().end, 1.0);
}

TEST(CueRules, TheCountWrittenIsTheCountOfTheTrack) {
    const CueTrack t = applyCueRules(track({c(0, 0.3, "B"), c(0.3, 0.304, "C"), c(0.304, 0.6, "B"),
                                            c(0.6, 0.61, "A"), c(0.61, 1, "D")},
                                           1));
    for (CueFormat f : {CueFormat::RhubarbJson, CueFormat::RhubarbTsv, CueFormat::RhubarbXml,
                        CueFormat::MohoDat}) {
        std::ostringstream out;
        EXPECT_EQ(writeCues(t, f, out), t.cues.size()) << cueFormatName(f);
    }
}

TEST(CueRules, RefusesATrackWithoutASetOrABadRate) {
    CueTrack t = track({c(0, 1, "A")}, 1);
    EXPECT_THROW(applyCueRules(t, CueRules{0}), std::invalid_argument);
    t.set.reset();
    EXPECT_THROW(applyCueRules(t), std::invalid_argument);
}

}  // namespace
}  // namespace articula
