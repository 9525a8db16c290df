// Lip-sync cue files out and in (docs/CUES.md): the writers byte for byte against the
// examples in Rhubarb Lip Sync's README and Moho's switch-data description, the readers on
// the same examples and a Papagayo project, ours -> every format -> ours, and the malformed
// corpus (tests/data/cues/malformed, the exact messages in malformed.expected).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "articula/library/library_io.hpp"
#include "articula/speech/cue_reader.hpp"
#include "articula/speech/cue_writer.hpp"
#include "articula/speech/pipeline.hpp"
#include "test_files.hpp"

namespace articula {
namespace {

const PoseLibrary& ruLibrary() {
    static const PoseLibrary lib = [] {
        LoadResult r = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
        if (!r.ok()) throw std::runtime_error(r.formatted());
        return *r.library;
    }();
    return lib;
}

using test::readFile;

MouthCue c(double start, double end, const char* value) {
    MouthCue cue;
    cue.start = start;
    cue.end = end;
    cue.value = value;
    return cue;
}

// Rhubarb's README: a person saying "Hi".
CueTrack hiTrack() {
    CueTrack t;
    t.set = MouthSet::Rhubarb;
    t.duration = 0.47;
    t.soundFile = "C:\\Users\\Daniel\\Desktop\\av\\hi\\hi.wav";
    t.cues = {c(0.00, 0.05, "X"), c(0.05, 0.27, "D"), c(0.27, 0.31, "C"), c(0.31, 0.43, "B"),
              c(0.43, 0.47, "X")};
    return t;
}

const char* const kHiTsv = "0.00\tX\n0.05\tD\n0.27\tC\n0.31\tB\n0.43\tX\n0.47\tX\n";
const char* const kHiXml =
    "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    "<rhubarbResult>\n"
    "  <metadata>\n"
    "    <soundFile>C:\\Users\\Daniel\\Desktop\\av\\hi\\hi.wav</soundFile>\n"
    "    <duration>0.47</duration>\n"
    "  </metadata>\n"
    "  <mouthCues>\n"
    "    <mouthCue start=\"0.00\" end=\"0.05\">X</mouthCue>\n"
    "    <mouthCue start=\"0.05\" end=\"0.27\">D</mouthCue>\n"
    "    <mouthCue start=\"0.27\" end=\"0.31\">C</mouthCue>\n"
    "    <mouthCue start=\"0.31\" end=\"0.43\">B</mouthCue>\n"
    "    <mouthCue start=\"0.43\" end=\"0.47\">X</mouthCue>\n"
    "  </mouthCues>\n"
    "</rhubarbResult>\n";
const char* const kHiJson =
    "{\n"
    "  \"metadata\": {\n"
    "    \"soundFile\": \"C:\\\\Users\\\\Daniel\\\\Desktop\\\\av\\\\hi\\\\hi.wav\",\n"
    "    \"duration\": 0.47\n"
    "  },\n"
    "  \"mouthCues\": [\n"
    "    { \"start\": 0.00, \"end\": 0.05, \"value\": \"X\" },\n"
    "    { \"start\": 0.05, \"end\": 0.27, \"value\": \"D\" },\n"
    "    { \"start\": 0.27, \"end\": 0.31, \"value\": \"C\" },\n"
    "    { \"start\": 0.31, \"end\": 0.43, \"value\": \"B\" },\n"
    "    { \"start\": 0.43, \"end\": 0.47, \"value\": \"X\" }\n"
    "  ]\n"
    "}\n";

std::string written(const CueTrack& track, CueFormat format, const CueWriteOptions& o = {}) {
    std::ostringstream out;
    writeCues(track, format, out, o);
    return out.str();
}

TEST(CueWriter, RhubarbFormatsAreTheReadmeExamplesByteForByte) {
    EXPECT_EQ(written(hiTrack(), CueFormat::RhubarbTsv), kHiTsv);
    EXPECT_EQ(written(hiTrack(), CueFormat::RhubarbXml), kHiXml);
    EXPECT_EQ(written(hiTrack(), CueFormat::RhubarbJson), kHiJson);
}

TEST(CueWriter, TimesAreRoundedToCentisecondsAndEmptiedCuesMerge) {
    CueTrack t;
    t.set = MouthSet::Rhubarb;
    t.duration = 0.4;
    // 0.104 -> 0.10, 0.1049 -> 0.10: the B cue is empty and goes; the two As become one.
    t.cues = {c(0, 0.104, "A"), c(0.104, 0.1049, "B"), c(0.1049, 0.3, "A"), c(0.3, 0.4, "D")};
    EXPECT_EQ(written(t, CueFormat::RhubarbTsv), "0.00\tA\n0.30\tD\n0.40\tX\n");
}

TEST(CueWriter, MohoDatKeysEveryChangeFromFrameOneAndTheLastFrame) {
    CueTrack t;
    t.set = MouthSet::Rhubarb;
    t.duration = 1.0;
    t.cues = {c(0, 0.5, "X"), c(0.5, 0.75, "D"), c(0.75, 1.0, "A")};
    // 24 fps: t = 0.5 is frame 13, 0.75 frame 19; frame 25 (t = 1.0, the end) is at rest.
    EXPECT_EQ(written(t, CueFormat::MohoDat), "MohoSwitch1\n1 X\n13 D\n19 A\n25 X\n");
    CueWriteOptions pb;
    pb.prestonBlairNames = true;
    pb.fps = 12;
    EXPECT_EQ(written(t, CueFormat::MohoDat, pb), "MohoSwitch1\n1 rest\n7 AI\n10 MBP\n13 rest\n");
    // Two cues starting in one frame (0.50 and 0.52 at 24 fps: frame 13): the first is kept;
    // a track ending in its last key's frame gets the closing key one frame later.
    CueTrack tight;
    tight.set = MouthSet::Rhubarb;
    tight.duration = 0.53;
    tight.cues = {c(0, 0.5, "X"), c(0.5, 0.52, "D"), c(0.52, 0.53, "B")};
    EXPECT_EQ(written(tight, CueFormat::MohoDat), "MohoSwitch1\n1 X\n13 D\n14 X\n");
}

void expectCues(const CueTrack& t, const std::vector<MouthCue>& want, double tolerance = 1e-9) {
    ASSERT_EQ(t.cues.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
        EXPECT_EQ(t.cues[k].value, want[k].value) << k;
        EXPECT_NEAR(t.cues[k].start, want[k].start, tolerance) << k;
        EXPECT_NEAR(t.cues[k].end, want[k].end, tolerance) << k;
    }
}

TEST(CueReader, ReadsTheReadmeExamplesInEveryRhubarbFormat) {
    for (const char* text : {kHiTsv, kHiXml, kHiJson}) {
        SCOPED_TRACE(text);
        const CueTrack t = readCueFile(text);
        ASSERT_TRUE(t.set);
        EXPECT_EQ(*t.set, MouthSet::Rhubarb);
        expectCues(t, hiTrack().cues);
        EXPECT_NEAR(t.duration, 0.47, 1e-9);
    }
    EXPECT_EQ(readCueFile(kHiJson).soundFile, hiTrack().soundFile);
    EXPECT_EQ(readCueFile(kHiXml).soundFile, hiTrack().soundFile);
}

TEST(CueReader, ReadsMohoSwitchDataAsTheMohoManualWritesIt) {
    // The manual's example: keys at frames 1, 2, 10, 22, 37, 40 (two repeating the shape).
    const CueTrack t = readCueFile("MohoSwitch1\n1 A\n2 A\n10 B\n22 A\n37 C\n40 C\n", 24);
    expectCues(t, {c(0, 1 / 24.0, "A"), c(1 / 24.0, 9 / 24.0, "A"), c(9 / 24.0, 21 / 24.0, "B"),
                   c(21 / 24.0, 36 / 24.0, "A"), c(36 / 24.0, 39 / 24.0, "C"),
                   c(39 / 24.0, 40 / 24.0, "C")});
}

TEST(CueReader, ReadsAPapagayoProjectsFirstVoiceInPrestonBlairNames) {
    const char* pgo =
        "lipsync version 1\nhi.wav\n24\n48\n2\n"
        "\tVoice 1\n\thi there\n\t1\n"
        "\t\thi there\n\t\t0\n\t\t23\n\t\t2\n"
        "\t\t\thi 0 11 1\n\t\t\t\t0 AI\n"
        "\t\t\tthere 12 23 2\n\t\t\t\t12 etc\n\t\t\t\t18 E\n"
        "\tVoice 2\n\t\n\t0\n";
    const CueTrack t = readCueFile(pgo);
    EXPECT_EQ(t.soundFile, "hi.wav");
    // AI -> D, etc -> B, and E is Preston Blair's E (Rhubarb's C) in a file of their names.
    expectCues(t, {c(0, 0.5, "D"), c(0.5, 0.75, "B"), c(0.75, 1.0, "C")});
    EXPECT_DOUBLE_EQ(t.duration, 2.0);
}

TEST(CueSource, DrivesThePosesThroughTheCueMapWithGapsAsPauses) {
    SpeechOptions o;
    o.source = SoundSourceKind::Cues;
    o.blend = BlendMode::Hold;
    o.restPadding = 0;
    const Speech s = speak("0.00\tA\n0.20\tD\n0.50\tX\n0.60\tF\n0.80\tX\n", ruLibrary(), o);
    std::vector<std::string> keys;
    for (const TimedSound& ts : s.timeline.sounds()) keys.push_back(ts.sound.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"м", "а", "rest", "у"}));
    EXPECT_EQ(s.timeline.sounds()[2].sound.kind, Sound::Kind::Pause);
    EXPECT_NEAR(s.timeline.sounds()[1].start, 0.2, 1e-9);
    EXPECT_NEAR(s.timeline.duration(), 0.8, 1e-9);
    // A plain START END KEY file speaks our keys; the gap 0.2..0.3 is a pause.
    const std::string file = "0 0.2 а\n0.3 0.5 м\n";
    const Speech plain = speak(file, ruLibrary(), o);
    ASSERT_EQ(plain.timeline.sounds().size(), 3u);
    EXPECT_EQ(plain.timeline.sounds()[1].sound.kind, Sound::Kind::Pause);
    EXPECT_NEAR(plain.timeline.sounds()[2].start, 0.3, 1e-9);
    EXPECT_EQ(plain.timeline.sounds()[2].sound.offset, file.find("м"));
}

TEST(CueSource, MinHoldDoesNotMoveACueFilesTimes) {
    // п has a min_hold in the Russian library; a 0.04 s cue stays 0.04 s.
    ASSERT_TRUE(ruLibrary().findPose("м")->minHold || ruLibrary().findPose("п")->minHold);
    SpeechOptions o;
    o.source = SoundSourceKind::Cues;
    o.restPadding = 0;
    const Speech s = speak("0 0.04 п\n0.04 0.08 м\n0.08 0.3 а\n", ruLibrary(), o);
    EXPECT_NEAR(s.timeline.sounds()[2].start, 0.08, 1e-9);
}

// Ours -> cue file -> ours: the same shapes at the same times (Rhubarb: to the centisecond;
// .dat: to the frame).
TEST(CueRoundTrip, EveryFormatGivesBackTheShapesAtTheirTimes) {
    const std::string text = "Мама мыла раму, съешь щи. Вот и всё!";
    const Speech ours = speak(text, ruLibrary());
    for (MouthSet set : {MouthSet::Rhubarb, MouthSet::Oculus}) {
        const CueTrack original = cuesFromTimeline(ours.timeline, ruLibrary(), set);
        for (CueFormat format : {CueFormat::RhubarbTsv, CueFormat::RhubarbJson,
                                 CueFormat::RhubarbXml, CueFormat::MohoDat}) {
            SCOPED_TRACE(std::string(cueFormatName(format)) + " " + std::string(mouthSetName(set)));
            CueWriteOptions w;
            w.fps = 30;
            const std::string file = written(original, format, w);
            SpeechOptions o;
            o.source = SoundSourceKind::Cues;
            o.blend = BlendMode::Hold;
            o.restPadding = 0;
            o.cueFps = 30;
            const Speech back = speak(file, ruLibrary(), o);
            const CueTrack again = cuesFromTimeline(back.timeline, ruLibrary(), set);
            const double tolerance = format == CueFormat::MohoDat ? 1 / 30.0 : 0.005 + 1e-9;
            ASSERT_EQ(again.cues.size(), original.cues.size());
            for (std::size_t k = 0; k < original.cues.size(); ++k) {
                EXPECT_EQ(again.cues[k].value, original.cues[k].value) << k;
                EXPECT_NEAR(again.cues[k].start, original.cues[k].start, tolerance) << k;
            }
            EXPECT_NEAR(back.timeline.duration(), ours.timeline.duration(), tolerance + 1 / 30.0);
        }
    }
}

TEST(CueSource, ALibraryWithoutACueMapSaysWhatToDo) {
    PoseLibrary lib = ruLibrary();
    lib.cueMap = {};
    SpeechOptions o;
    o.source = SoundSourceKind::Cues;
    try {
        speak(kHiTsv, lib, o);
        FAIL() << "no error";
    } catch (const CueError& e) {
        EXPECT_EQ(cueErrorMessage("hi.tsv", e),
                  "hi.tsv: the file's cues are rhubarb shapes, and the library has no "
                  "\"rhubarb\" cue map to read them with: add one under \"cue_map\" "
                  "(docs/CUES.md) or give one with --cue-map FILE");
    }
    EXPECT_THROW(cuesFromTimeline(speak("ма", lib).timeline, lib, MouthSet::Rhubarb),
                 std::invalid_argument);
}

TEST(CueReader, EveryMalformedFileOfTheCorpusGivesItsExactMessage) {
    const std::string dir = std::string(ARTICULA_TEST_DATA) + "/cues/malformed";
    std::ifstream expected(std::string(ARTICULA_TEST_DATA) + "/cues/malformed.expected");
    std::set<std::string> listed;
    std::string line;
    SpeechOptions o;
    o.source = SoundSourceKind::Cues;
    while (std::getline(expected, line)) {
        const std::size_t tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << line;
        const std::string name = line.substr(0, tab);
        listed.insert(name);
        try {
            speak(readFile(dir + "/" + name), ruLibrary(), o);
            ADD_FAILURE() << name << ": read without an error";
        } catch (const CueError& e) {
            EXPECT_EQ(cueErrorMessage(name, e), line.substr(tab + 1));
        }
    }
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++files;
        EXPECT_TRUE(listed.count(entry.path().filename().string()))
            << entry.path() << " has no expected message";
    }
    EXPECT_GE(files, 30u);
}

}  // namespace
}  // namespace articula
