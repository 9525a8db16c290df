// Every file in tests/data/libraries/broken/ is refused with exactly the issues listed here
// (pointer, message and, for syntax errors, line:column). A new file must be added here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "articula/library/library_io.hpp"
#include "test_files.hpp"

namespace articula {
namespace {

struct Expected {
    std::string pointer;
    std::string message;
    int line = 0;
    int column = 0;
};

const std::map<std::string, std::vector<Expected>>& corpus() {
    static const std::map<std::string, std::vector<Expected>> c = {
        {"syntax_missing_colon.json",
         {{"", "syntax error: unexpected string literal; expected ':'", 3, 10}}},
        {"syntax_nan.json",
         {{"", "syntax error: invalid literal; last read: '\"default_duration\": N'", 8, 23}}},
        {"syntax_truncated.json",
         {{"", "syntax error: unexpected end of input; expected '[', '{', or a literal", 31, 1}}},
        {"empty.json",
         {{"", "syntax error: unexpected end of input; expected '[', '{', or a literal", 1, 1}}},
        {"invalid_utf8.json",
         {{"",
           "syntax error: invalid string: ill-formed UTF-8 byte; last read: '\"test \xef\xbf\xbd'",
           3, 17}}},
        {"number_overflow.json",
         {{"/muscles/0/sigma", "number 1e999 is out of range (not a finite double)", 37, 82}}},
        {"not_an_object.json",
         {{"", "the document must be a JSON object (a pose library), got an array"}}},
        {"deep_nesting.json",
         {{"/name" +
               [] {
                   std::string p;
                   for (int k = 0; k < 63; ++k) p += "/0";
                   return p;
               }(),
           "nested deeper than 64 levels"}}},
        {"duplicate_json_keys.json",
         {{"/muscles/0/sigma", "duplicate key \"sigma\" (the last one is used)"}}},
        {"wrong_types.json",
         {{"/name", "must be a string, got 5"},
          {"/default_duration", "must be a number, got \"fast\""},
          {"/head/nu", "must be an integer, got \"8\""},
          {"/poses", "must be an array of poses, got an object"}}},
        {"center_out_of_range.json",
         {{"/muscles/0/center/0", "column i must be in [0, 8), got 8"},
          {"/muscles/1/center/1", "row j must be in [0, 4], got 4.5"}}},
        {"bad_names_amplitudes_sigma.json",
         {{"/muscles/0/sigma", "must be at most 256 grid steps, got 300"},
          {"/muscles/1/sigma", "must be at least 0.01 grid steps, got 0.001"},
          {"/poses/1/muscles/jaw/beta0", "must be in [-20, 20], got -25"},
          {"/poses/1/muscles/jaw/r0", "must be in [-6, 6], got 6.5"},
          {"/poses/2/muscles/jaw/alpha0", "must be in [-20, 20], got 1000000"},
          {"/poses/3/key", "must not start or end with a space, got \" ь\""},
          {"/aliases/ы ", "an alias must not start or end with a space, got \"ы \""}}},
        {"sigma_not_positive.json",
         {{"/muscles/0/sigma", "must be > 0, got -1"},
          {"/muscles/1/sigma", "must be > 0, got 0"},
          {"/poses/2/muscles/jaw/sigma", "must be > 0, got 0"}}},
        {"missing_head.json", {{"/head", "required field is missing"}}},
        {"net_too_large.json",
         {{"/head/nu", "the control net may have at most 256 columns, got 300"}}},
        {"net_wrong_row_count.json", {{"/head/net", "has 4 rows, expected nv = 5"}}},
        {"bad_net_values.json",
         {{"/head/net/0/0/2", "r (distance from the head centre) must be > 0, got 0"},
          {"/head/net/1/0/1", "beta (latitude) must be in [-pi/2, pi/2], got 2"},
          {"/head/net/2", "has 7 points, expected nu = 8"},
          {"/head/net/3/1", "must be [alpha, beta, r], got an array of 2"}}},
        {"bad_orders.json",
         {{"/head/order/0", "must be in 2..6, got 7"},
          {"/head/order/1", "order in v (6) is larger than the 5 control rows"}}},
        {"bad_landmarks.json",
         {{"/head/landmarks/nose_tip/0", "u must be in [0, 1), got 1"},
          {"/head/landmarks/brow/1", "v must be in [0, 1], got 1.5"},
          {"/head/landmarks/chin", "required landmark is missing"}}},
        {"duplicate_pose_keys.json",
         {{"/poses/2/key", "duplicate pose key \"а\" (first at /poses/1)"}}},
        {"duplicate_muscle_names.json",
         {{"/muscles/1/name", "duplicate muscle name \"jaw\" (first at /muscles/0)"},
          // Renaming corner_left to jaw really leaves its mirror and poses dangling.
          {"/muscles/2/mirror_of", "names no muscle: \"corner_left\""},
          {"/poses/1/muscles/corner_left", "unknown muscle \"corner_left\""},
          {"/poses/2/muscles/corner_left", "unknown muscle \"corner_left\""}}},
        {"unknown_fields.json",
         {{"/colour", "unknown field \"colour\""},
          {"/muscles/0/sigm", "unknown field \"sigm\" (did you mean \"sigma\"?)"},
          {"/muscles/0/sigma", "required field is missing"}}},
        {"unknown_muscle_in_pose.json",
         {{"/poses/1/muscles/jawx", "unknown muscle \"jawx\" (did you mean \"jaw\"?)"}}},
        {"mirror_set_directly.json",
         {{"/poses/1/muscles/corner_right",
           "\"corner_right\" is the mirror of \"corner_left\"; set \"corner_left\" instead (the "
           "mirror follows it)"}}},
        {"bad_mirror.json",
         {{"/muscles/5/center", "not allowed on a mirror muscle (derived from its twin)"},
          {"/muscles/3/mirror_of", "names no muscle: \"lip_left\""},
          {"/muscles/4/mirror_of",
           "\"corner_right\" is itself a mirror (of \"corner_left\"); name the muscle it "
           "mirrors"}}},
        {"missing_rest.json",
         {{"/poses", "there is no \"rest\" pose (every library needs the face at rest)"}}},
        {"bad_alias.json",
         {{"/aliases/ё", "names no pose: \"е\""},
          {"/aliases/а", "\"а\" is a pose key itself; an alias would hide that pose"}}},
        {"newer_version.json",
         {{"/format_version",
           "format version 2 is newer than this articula supports (1); update articula"}}},
        {"fallback_missing.json", {{"/fallback_pose", "required when unknown is \"fallback\""}}},
        {"bad_unknown_policy.json",
         {{"/unknown", "must be \"skip\" or \"fallback\", got \"guess\""},
          {"/fallback_pose", "names no pose: \"x\""}}},
        {"bad_mask.json",
         {{"/muscles/0/mask/rows", "first row (3) is above the last (1)"},
          {"/muscles/0/mask/columns/1", "must be in 0..7, got 9"}}},
        {"bad_durations.json",
         {{"/default_duration", "must be > 0 seconds, got 0"},
          {"/pauses/comma", "must be >= 0 seconds, got -1"},
          {"/poses/2/duration", "must be > 0 seconds, got -0.1"},
          {"/poses/2/min_hold", "must be at most 60 seconds, got 100"}}},
        {"bad_language.json",
         {{"/language",
           "must be a BCP 47 language tag such as \"ru\" or \"en-GB\" (or empty), got "
           "\"русский\""}}},
    };
    return c;
}

std::string brokenDir() {
    return std::string(ARTICULA_TEST_DATA) + "/libraries/broken";
}

using test::readFile;

TEST(BrokenLibraries, EveryFileGivesItsSpecificIssues) {
    for (const auto& [name, expected] : corpus()) {
        SCOPED_TRACE(name);
        const LoadResult r = parseLibrary(readFile(brokenDir() + "/" + name), name);
        EXPECT_FALSE(r.ok());
        EXPECT_FALSE(r.library.has_value());
        ASSERT_EQ(r.issues.size(), expected.size()) << r.formatted();
        for (std::size_t k = 0; k < expected.size(); ++k) {
            EXPECT_EQ(r.issues[k].pointer, expected[k].pointer);
            EXPECT_EQ(r.issues[k].message, expected[k].message);
            EXPECT_EQ(r.issues[k].line, expected[k].line);
            EXPECT_EQ(r.issues[k].column, expected[k].column);
            EXPECT_FALSE(r.issues[k].warning);
        }
    }
}

TEST(BrokenLibraries, EveryFileInTheCorpusIsListed) {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(brokenDir())) {
        const std::string name = entry.path().filename().string();
        EXPECT_TRUE(corpus().count(name)) << name << " has no expected issues in this test";
        ++files;
    }
    EXPECT_EQ(files, corpus().size());
}

TEST(BrokenLibraries, FormattedNamesFileAndPlace) {
    const auto r = loadLibrary(brokenDir() + "/sigma_not_positive.json");
    EXPECT_EQ(r.file, brokenDir() + "/sigma_not_positive.json");
    const std::string f =
        parseLibrary(readFile(brokenDir() + "/sigma_not_positive.json"), "ru.json").formatted();
    EXPECT_EQ(f,
              "ru.json: /muscles/0/sigma: must be > 0, got -1\n"
              "ru.json: /muscles/1/sigma: must be > 0, got 0\n"
              "ru.json: /poses/2/muscles/jaw/sigma: must be > 0, got 0\n");
    EXPECT_EQ(
        parseLibrary(readFile(brokenDir() + "/syntax_missing_colon.json"), "ru.json").formatted(),
        "ru.json:3:10: syntax error: unexpected string literal; expected ':'\n");
}

}  // namespace
}  // namespace articula
