// Cue files the fuzzer (fuzz/fuzz_cues.cpp) found mishandled, each with its fix, and its
// whole corpus (fuzz/corpus/fuzz_cues: the seeds and those inputs) read the way the fuzz
// target reads it, so the Release build (GCC, no libFuzzer) runs them too.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "articula/speech/cue_reader.hpp"

namespace articula {
namespace {

std::string errorOf(std::string_view bytes) {
    try {
        readCueFile(bytes);
    } catch (const CueError& e) {
        return e.located();
    }
    return "";
}

// "0.00 X / 0 PP": the first line lasts no time, so it made no cue and its X was never
// checked: the file read as an empty Oculus track. Every line's shape is checked now.
TEST(CueReaderFuzzRegression, ALineAtTheTimeOfTheNextStillHasItsShapeChecked) {
    EXPECT_EQ(errorOf("0.00\tX\n0\tPP"),
              "2:3: mouth shape \"PP\" is from another set than the cues before it (Rhubarb "
              "letters, Preston Blair names and Oculus visemes do not mix)");
    EXPECT_EQ(errorOf("0.00\tbogus\n0.00\tX\n0.5\tX\n").substr(0, 32),
              "1:6: unknown mouth shape \"bogus\"");
    const CueTrack t = readCueFile("0.00\tX\n0.00\tD\n0.5\tX\n");
    ASSERT_EQ(t.cues.size(), 1u);  // the empty X cue is dropped once checked
    EXPECT_EQ(t.cues[0].value, "D");
    EXPECT_DOUBLE_EQ(t.cues[0].start, 0.0);
    EXPECT_DOUBLE_EQ(t.cues[0].end, 0.5);
}

TEST(CueReaderFuzzRegression, EmptyJsonAndXmlCuesHaveTheirShapeCheckedAndAddNoDuration) {
    EXPECT_EQ(errorOf(R"({"mouthCues": [{"start": 0, "end": 1, "value": "A"},
                                        {"start": 2, "end": 2, "value": "nope"}]})")
                  .substr(0, 41),
              "/mouthCues/1/value: unknown mouth shape \"");
    EXPECT_EQ(errorOf("<rhubarbResult><mouthCues><mouthCue start=\"0\" end=\"1\">A</mouthCue>"
                      "<mouthCue start=\"1\" end=\"1\">nope</mouthCue></mouthCues></rhubarbResult>")
                  .substr(0, 32),
              "1:95: unknown mouth shape \"nope\"");
    const CueTrack t = readCueFile(R"({"mouthCues": [{"start": 0, "end": 1, "value": "A"},
                                                   {"start": 5, "end": 5, "value": "B"}]})");
    ASSERT_EQ(t.cues.size(), 1u);
    EXPECT_DOUBLE_EQ(t.duration, 1.0);
}

// "1e308 X": a finite time, but the timeline made of it ended at infinity. Times are bounded
// by the longest track now, in every format, and refused at their cue.
TEST(CueReaderFuzzRegression, TimesPastTheLongestTrackAreRefusedAtTheirCue) {
    EXPECT_EQ(errorOf("1e308\tX\n"), "1:7: the cue ends at 1e+308 s, past 172800 s (48 hours)");
    EXPECT_EQ(errorOf("0\t172801\tа\n"),
              "1:10: the cue ends at 172801 s, past 172800 s (48 hours)");
    EXPECT_EQ(errorOf(R"({"mouthCues": [{"start": 0, "end": 1e300, "value": "A"}]})").substr(0, 30),
              "/mouthCues/0/value: the cue en");
    EXPECT_NO_THROW(readCueFile("0\tA\n172800\tX\n"));
}

TEST(CueReaderFuzzRegression, EveryCorpusFileReadsOrIsRefusedWithAPlace) {
    const std::filesystem::path dir =
        std::filesystem::path(ARTICULA_TEST_DATA) / "../../fuzz/corpus/fuzz_cues";
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        std::ifstream in(entry.path(), std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        const std::string input = s.str();
        if (input.empty()) continue;
        ++files;
        static constexpr double kFps[8] = {24, 25, 30, 1, 1000, 0.001, 23.976, 0};
        const std::string_view bytes = std::string_view(input).substr(1);  // after the fps byte
        try {
            const CueTrack t = readCueFile(bytes, kFps[input[0] & 7]);
            double previousEnd = 0;
            for (const MouthCue& c : t.cues) {
                EXPECT_TRUE(c.end > c.start && c.start >= previousEnd - 1e-9) << entry.path();
                EXPECT_LE(c.end, t.duration + 1e-9) << entry.path();
                previousEnd = c.end;
            }
        } catch (const CueError& e) {
            EXPECT_FALSE(e.message().empty()) << entry.path();
        }
    }
    EXPECT_GE(files, 40u);
}

}  // namespace
}  // namespace articula
