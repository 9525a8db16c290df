// The library's "sound_source" and "espeak" fields (poses/FORMAT.md): read, written back byte
// for byte, and refused with the place and the reason when wrong; the schema says the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "articula/io/strict_json.hpp"
#include "articula/library/library_io.hpp"
#include "articula/library/library_rules.hpp"
#include "test_files.hpp"

namespace articula {
namespace {

using test::readFile;

// The small test library with `extra` fields added at the top level.
std::string smallWith(const nlohmann::ordered_json& extra) {
    auto doc = nlohmann::ordered_json::parse(
        readFile(std::string(ARTICULA_TEST_DATA) + "/libraries/small.json"));
    for (const auto& [k, v] : extra.items()) doc[k] = v;
    return doc.dump(2);
}

std::vector<std::string> issuesOf(const std::string& text) {
    std::vector<std::string> out;
    for (const auto& i : parseLibrary(text, "t.json").issues)
        out.push_back(i.pointer + ": " + i.message);
    return out;
}

TEST(LibraryEspeak, AbsentMeansLettersAndNoMap) {
    const LoadResult r = parseLibrary(smallWith({}), "t.json");
    ASSERT_TRUE(r.ok()) << r.formatted();
    EXPECT_EQ(r.library->soundSource, PreferredSource::Letters);
    EXPECT_FALSE(r.library->espeak.has_value());
    EXPECT_EQ(serializeLibrary(*r.library).find("espeak"), std::string::npos);
}

TEST(LibraryEspeak, ReadAndWrittenBack) {
    const std::string text = smallWith(
        {{"sound_source", "espeak"},
         {"espeak",
          {{"voice", "en-us"}, {"phonemes", {{"a#", "а"}, {"m", "о"}, {"_:", "rest"}}}}}});
    const LoadResult r = parseLibrary(text, "t.json");
    ASSERT_TRUE(r.ok()) << r.formatted();
    const PoseLibrary& lib = *r.library;
    EXPECT_EQ(lib.soundSource, PreferredSource::Espeak);
    ASSERT_TRUE(lib.espeak);
    EXPECT_EQ(lib.espeak->voice, "en-us");
    EXPECT_EQ(lib.espeak->phonemes.size(), 3u);
    EXPECT_EQ(lib.espeak->phonemes.at("a#"), "а");
    EXPECT_EQ(lib.espeak->phonemes.at("_:"), "rest");
    const std::string saved = serializeLibrary(lib);
    const LoadResult again = parseLibrary(saved, "saved.json");
    ASSERT_TRUE(again.ok()) << again.formatted() << saved;
    EXPECT_EQ(again.library->espeak, lib.espeak);
    EXPECT_EQ(again.library->soundSource, PreferredSource::Espeak);
    EXPECT_EQ(serializeLibrary(*again.library), saved);
    // An empty map is kept too (a library being started).
    PoseLibrary empty = lib;
    empty.espeak->phonemes.clear();
    const LoadResult e = parseLibrary(serializeLibrary(empty), "e.json");
    ASSERT_TRUE(e.ok()) << e.formatted();
    EXPECT_TRUE(e.library->espeak->phonemes.empty());
}

TEST(LibraryEspeak, MistakesAreLocatedAndExplained) {
    EXPECT_EQ(issuesOf(smallWith({{"sound_source", "espeak"}})),
              std::vector<std::string>{"/sound_source: \"espeak\" requires an \"espeak\" object "
                                       "(voice and phonemes)"});
    EXPECT_EQ(issuesOf(smallWith({{"sound_source", "sphinx"}})),
              std::vector<std::string>{
                  "/sound_source: must be \"letters\" or \"espeak\", got \"sphinx\""});
    const auto bad = issuesOf(smallWith(
        {{"espeak",
          {{"voice", "en us"},
           {"phonemes", {{"a b", "а"}, {"m", "мм"}, {"x", 3}, {"01234567890123456", "а"}}}}}}));
    auto has = [&](const std::string& prefix) {
        return std::any_of(bad.begin(), bad.end(),
                           [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
    };
    EXPECT_EQ(bad.size(), 5u) << ::testing::PrintToString(bad);
    EXPECT_TRUE(
        has("/espeak/voice: must be an eSpeak NG voice name (letters, digits, - _ + /), "
            "got \"en us\""));
    EXPECT_TRUE(
        has("/espeak/phonemes/01234567890123456: a phoneme must be at most 16 "
            "characters long, got 17"));
    EXPECT_TRUE(has("/espeak/phonemes/a b: a phoneme must be printable ASCII"));
    EXPECT_TRUE(has("/espeak/phonemes/m: names no pose: \"мм\""));
    EXPECT_TRUE(has("/espeak/phonemes/x: must be a string, got 3"));
    EXPECT_EQ(issuesOf(smallWith({{"espeak", {{"phonemes", nlohmann::json::object()}}}})).at(0),
              "/espeak/voice: required field is missing");
    EXPECT_EQ(issuesOf(smallWith({{"espeak", {{"voice", "ru"}, {"phonems", {}}}}})).size(), 2u);
}

const nlohmann::json& schema() {
    static const nlohmann::json doc = nlohmann::json::parse(
        readFile((std::filesystem::path(ARTICULA_POSES_DIR) / "schema.json").string()));
    return doc;
}

TEST(LibraryEspeak, SchemaPatternsAreTheRules) {
    const auto& espeak = schema().at("properties").at("espeak");
    const std::regex voice(espeak.at("properties").at("voice").at("pattern").get<std::string>());
    for (const char* v : {"ru", "en-us", "roa/it", "en+f3", "a_b", "", "en us", "ру",
                          "0123456789012345678901234567890123456789012345678901234567890123",
                          "01234567890123456789012345678901234567890123456789012345678901234"})
        EXPECT_EQ(std::regex_search(v, voice), rules::checkEspeakVoice(v).empty()) << v;
    const std::regex mnemonic(espeak.at("properties")
                                  .at("phonemes")
                                  .at("propertyNames")
                                  .at("pattern")
                                  .get<std::string>());
    for (const char* m : {"a", "a#", "t;", "@-", "_:", "", "a b", "\t", "й", "0123456789abcdef",
                          "0123456789abcdefg"})
        EXPECT_EQ(std::regex_search(m, mnemonic), rules::checkPhonemeMnemonic(m).empty()) << m;
    EXPECT_EQ(schema().at("properties").at("sound_source").at("enum"),
              nlohmann::json::array({"letters", "espeak"}));
}

}  // namespace
}  // namespace articula
