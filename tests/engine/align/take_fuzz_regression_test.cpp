// Take files the fuzzer (fuzz/fuzz_take.cpp) found mishandled, each with its fix, and its
// whole corpus (fuzz/corpus/fuzz_take) read as the fuzz target reads it: every take that
// reads is written back and reads again to the same JSON.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "articula/align/take.hpp"

namespace articula {
namespace {

std::string withAlignment(const std::string& alignment) {
    return R"({"format_version": 1, "recording": "a.wav", "transcript": "hi", "voice": "en",
               "alignment": )" +
           alignment + "}";
}

std::string errorOf(const std::string& json) {
    try {
        parseTake(json, "t.take.json");
    } catch (const TakeError& e) {
        return e.what();
    }
    return "";
}

// offset + length overflowed a long long (undefined behaviour) for two values near 2^62.
TEST(TakeFuzzRegression, HugeWordOffsetAndLengthAreRefusedWithoutOverflow) {
    EXPECT_EQ(errorOf(withAlignment(R"({"duration": 1, "phonemes": [], "words": [
                  {"offset": 4611686018427387904, "length": 4611686018427387904,
                   "start": 0, "end": 0}]})")),
              "t.take.json: /alignment/words/0: offset and length must lie inside the "
              "transcript (2 bytes)");
}

// A duration under half a microsecond read, then was written as 0, which the reader refuses:
// a saved take did not reopen. Times are kept to the microsecond as soon as they are read.
TEST(TakeFuzzRegression, TimesAreCheckedAsTheyWillBeWritten) {
    EXPECT_EQ(errorOf(withAlignment(R"({"duration": 1e-7, "phonemes": [], "words": []})")),
              "t.take.json: /alignment/duration: must be at least a microsecond (0.000001), got "
              "1e-07");
    EXPECT_EQ(
        errorOf(withAlignment(R"({"duration": 1e300, "phonemes": [], "words": []})")),
        "t.take.json: /alignment/duration: must be a time of at most 1e+09 seconds, got 1e+300");
    const Take t = parseTake(withAlignment(R"({"duration": 1.0000004, "phonemes": [
                      {"phoneme": "h", "start": 0.1234564, "end": 1.0000014}], "words": []})"),
                             "t.take.json");
    EXPECT_EQ(t.alignment->duration, 1.0);
    EXPECT_EQ(t.alignment->phonemes[0].start, 0.123456);
    EXPECT_EQ(t.alignment->phonemes[0].end, 1.000001);
    EXPECT_EQ(takeToJson(parseTake(takeToJson(t), "again")), takeToJson(t));
}

// A word's confidence was not range-checked: 1e306 was written as 1e309, i.e. null.
TEST(TakeFuzzRegression, AWordsConfidenceIsInZeroToOne) {
    EXPECT_EQ(errorOf(withAlignment(R"({"duration": 1, "phonemes": [], "words": [
                  {"offset": 0, "length": 2, "start": 0, "end": 1, "confidence": 1e306}]})")),
              "t.take.json: /alignment/words/0/confidence: must be in 0..1");
}

// A key holding a newline put a raw newline in the JSON pointer of its problem, so the
// message had a line naming no file (and an escape sequence would have reached the terminal).
TEST(TakeFuzzRegression, KeysInMessagesAreShownNeverObeyed) {
    const std::string e = errorOf("{\"a\\nb\": 1, \"\\u001b[2J\": 2}");
    EXPECT_EQ(e.find('\x1b'), std::string::npos);
    std::istringstream lines(e);
    std::string line;
    std::size_t n = 0;
    while (std::getline(lines, line)) {
        EXPECT_EQ(line.rfind("t.take.json: /", 0), 0u) << line;
        ++n;
    }
    EXPECT_EQ(n, 6u);  // the 2 unknown fields, the 4 required ones missing
    EXPECT_NE(e.find("t.take.json: /a\\x0ab: unknown field \"a\\x0ab\""), std::string::npos) << e;
}

TEST(TakeFuzzRegression, EveryCorpusTakeReadsAgainAfterASaveOrIsRefusedByPlace) {
    const std::filesystem::path dir =
        std::filesystem::path(ARTICULA_TEST_DATA) / "../../fuzz/corpus/fuzz_take";
    std::size_t files = 0, read = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        std::ifstream in(entry.path(), std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        ++files;
        try {
            const Take t = parseTake(s.str(), "f.take.json");
            ++read;
            EXPECT_EQ(takeToJson(parseTake(takeToJson(t), "f.take.json")), takeToJson(t))
                << entry.path();
        } catch (const TakeError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("f.take.json:", 0), 0u) << entry.path();
        }
    }
    EXPECT_GE(files, 8u);
    EXPECT_GE(read, 2u);
}

}  // namespace
}  // namespace articula
