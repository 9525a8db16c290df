// Pose library files: round trips, deterministic bytes, limits and robustness.
#include "articula/library/library_io.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "articula/head/muscle_field.hpp"
#include "articula/io/strict_json.hpp"
#include "library_test_support.hpp"
#include "test_files.hpp"

namespace articula {
namespace {

using test::readFile;

std::string smallPath() {
    return std::string(ARTICULA_TEST_DATA) + "/libraries/small.json";
}

PoseLibrary parsedOrFail(const std::string& text) {
    LoadResult r = parseLibrary(text, "test.json");
    EXPECT_TRUE(r.ok()) << r.formatted();
    return r.library ? *r.library : PoseLibrary{};
}

// The issues of parsing `text` as "pointer: message" lines.
std::vector<std::string> issuesOf(const std::string& text) {
    std::vector<std::string> out;
    for (const auto& i : parseLibrary(text, "t.json").issues)
        out.push_back((i.warning ? "warning: " : "") + i.pointer + ": " + i.message);
    return out;
}

OrderedJson smallJson() {
    return parseStrictJson(readFile(smallPath())).value;
}

TEST(LibraryIo, CheckedInFixtureLoadsAndIsInCanonicalForm) {
    const LoadResult r = loadLibrary(smallPath());
    ASSERT_TRUE(r.ok()) << r.formatted();
    EXPECT_TRUE(r.issues.empty());
    const PoseLibrary& lib = *r.library;
    EXPECT_EQ(lib.name, "test library");
    EXPECT_EQ(lib.head.spec, (SurfaceSpec{8, 5, 4, 4}));
    EXPECT_EQ(lib.muscles.size(), 3u);
    EXPECT_EQ(lib.poses.size(), 4u);
    EXPECT_EQ(lib.aliases.at("ы"), "а");
    EXPECT_TRUE(lib.findPose("ь")->keepsPrevious);
    EXPECT_EQ(lib.findPose("о")->muscles.at("jaw").sigma, 2.5);
    // The mirror's derived centre is filled in on load.
    EXPECT_EQ(lib.muscles[2].centerI, 2.0);
    EXPECT_EQ(lib.muscles[2].mask.columns, std::make_pair(1, 4));
    // Saving what was loaded gives the file back byte for byte.
    EXPECT_EQ(serializeLibrary(lib), readFile(smallPath()));
}

TEST(LibraryIo, LoadSaveLoadIsIdenticalAndSaveIsByteStable) {
    PoseLibrary original = test::makeTestLibrary();
    original.head.rest[5].beta = test::kPi / 2;  // a pole, not exactly printable in 9 digits
    original.head.rest[6].alpha = 1.0 / 3.0;
    original.unknown = UnknownPolicy::Fallback;
    original.fallbackPose = "rest";
    original.pauses = {0.1, 0.3, 0.7};
    const std::string first = serializeLibrary(original);
    const PoseLibrary loaded = parsedOrFail(first);
    const std::string second = serializeLibrary(loaded);
    const PoseLibrary reloaded = parsedOrFail(second);
    EXPECT_EQ(first, second);
    EXPECT_EQ(serializeLibrary(reloaded), second);
    test::expectSameLibrary(loaded, reloaded);  // exact
    // Memory -> file keeps 9 significant digits; mirrors come back resolved.
    original.muscles = resolveMirrors(original);
    test::expectSameLibrary(original, loaded, 1e-8);
    EXPECT_EQ(loaded.head.rest[5].beta, test::kPi / 2);  // read back as the pole itself
}

TEST(LibraryIo, NumbersHaveAtMostNineSignificantDigits) {
    PoseLibrary lib = test::makeTestLibrary();
    lib.defaultDuration = 0.2;
    lib.pauses.word = 1.0 / 3.0;
    lib.pauses.comma = -0.0 + 0.0;
    lib.poses[1].muscles["jaw"] = {-0.0, 1.5e-5, 12345678912.0, std::nullopt};
    const std::string s = serializeLibrary(lib);
    EXPECT_NE(s.find("\"default_duration\": 0.2,"), std::string::npos);
    EXPECT_NE(s.find("\"word\": 0.333333333,"), std::string::npos);
    EXPECT_NE(s.find("\"comma\": 0,"), std::string::npos);
    EXPECT_NE(s.find("\"jaw\": {\"alpha0\": 0, \"beta0\": 1.5e-05, \"r0\": 1.23456789e+10}"),
              std::string::npos)
        << s;
    EXPECT_NE(s.find("\"order\": [4, 4]"), std::string::npos);
}

TEST(LibraryIo, PeriodicCoordinatesNeverRoundUpToThePeriod) {
    PoseLibrary lib = test::makeTestLibrary();
    lib.muscles[0].centerI = 12.0 - 1e-12;  // would print as 12, outside [0, 12)
    lib.head.landmarks[0].u = 1.0 - 1e-12;  // would print as 1, outside [0, 1)
    const PoseLibrary back = parsedOrFail(serializeLibrary(lib));
    EXPECT_EQ(back.muscles[0].centerI, 0.0);
    EXPECT_EQ(back.head.landmarks[0].u, 0.0);
}

TEST(LibraryIo, LayoutIsOneMusclePerLineAndOnePosePerBlock) {
    const std::string s = serializeLibrary(test::makeTestLibrary(8, 5));
    EXPECT_NE(s.find("\n    {\"name\": \"jaw\", \"description\": \"opens the mouth\", \"center\": "
                     "[4, 2], \"sigma\": 1.5, \"mask\": {\"rows\": [0, 3]}},\n"),
              std::string::npos);
    EXPECT_NE(s.find("\n    {\"name\": \"corner_right\", \"description\": \"mirror\", "
                     "\"mirror_of\": \"corner_left\"}\n"),
              std::string::npos);
    EXPECT_NE(s.find("    {\n      \"key\": \"ь\",\n      \"keeps_previous\": true,\n      "
                     "\"muscles\": {}\n    }\n"),
              std::string::npos)
        << s;
    // Pose entries follow the library's muscle order (jaw before corner_left), not the
    // alphabet.
    const auto a = s.find("\"key\": \"а\"");
    ASSERT_NE(a, std::string::npos);
    EXPECT_LT(s.find("        \"jaw\": ", a), s.find("        \"corner_left\": ", a));
    EXPECT_EQ(s.back(), '\n');
}

TEST(LibraryIo, StringsAreEscapedOnlyWhereJsonRequires) {
    PoseLibrary lib = test::makeTestLibrary();
    lib.name = "Русский \"тест\"\\\n\t\x01 ё";
    lib.poses[1].label = "ё/~";
    const std::string s = serializeLibrary(lib);
    EXPECT_NE(s.find("\"name\": \"Русский \\\"тест\\\"\\\\\\n\\t\\u0001 ё\""), std::string::npos);
    const PoseLibrary back = parsedOrFail(s);
    EXPECT_EQ(back.name, lib.name);
    EXPECT_EQ(back.poses[1].label, "ё/~");
}

TEST(LibraryIo, SerializeRefusesWhatCouldNotBeReadBack) {
    PoseLibrary lib = test::makeTestLibrary();
    lib.head.rest[13].r = std::nan("");
    try {
        serializeLibrary(lib);
        FAIL() << "expected invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("/head/net/1/1/2 is not a finite number"),
                  std::string::npos)
            << e.what();
    }
    lib = test::makeTestLibrary();
    lib.poses[2].label = "bad \xC3";
    try {
        serializeLibrary(lib);
        FAIL() << "expected invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("/poses/2/label is not valid UTF-8"),
                  std::string::npos)
            << e.what();
    }
}

TEST(LibraryIo, ReportsAllProblemsAtOnce) {
    OrderedJson doc = smallJson();
    doc["name"] = nullptr;
    doc["head"]["net"][2][3][1] = "up";
    doc["muscles"][1]["sigma"] = -2;
    doc["poses"][1]["muscles"]["jaw"]["r0"] = true;
    doc["poses"][3]["keeps_previous"] = "yes";
    doc["aliases"]["ё"] = "е";
    EXPECT_EQ(issuesOf(doc.dump()),
              (std::vector<std::string>{
                  "/name: must be a string, got null",
                  "/head/net/2/3/1: must be a number, got \"up\"",
                  "/muscles/1/sigma: must be > 0, got -2",
                  "/poses/1/muscles/jaw/r0: must be a number, got true",
                  "/poses/3/keeps_previous: must be true or false, got \"yes\"",
                  "/aliases/ё: names no pose: \"е\"",
              }));
}

TEST(LibraryIo, WarningsDoNotMakeALibraryInvalid) {
    OrderedJson doc = smallJson();
    doc["poses"][3]["muscles"]["jaw"] = {{"beta0", 0.1}};
    doc["poses"][0]["muscles"]["jaw"] = {{"r0", 0.01}};
    const LoadResult r = parseLibrary(doc.dump(), "ru.json");
    EXPECT_TRUE(r.ok());
    ASSERT_TRUE(r.library.has_value());
    EXPECT_EQ(r.formatted(),
              "ru.json: warning: /poses/0/muscles: the rest pose moves muscles, so the face at "
              "rest is not the head's rest net\n"
              "ru.json: warning: /poses/3/muscles: ignored: the pose keeps the previous shape "
              "(keeps_previous is true)\n");
}

TEST(LibraryIo, OmittedAmplitudesAndOptionalFieldsTakeDefaults) {
    OrderedJson doc = smallJson();
    doc["poses"][1]["muscles"]["jaw"] = {{"beta0", -0.5}};
    doc["poses"][0].erase("muscles");
    for (const char* f : {"name", "author", "license", "language", "alphabet", "default_duration",
                          "pauses", "unknown", "aliases"})
        doc.erase(f);
    const PoseLibrary lib = parsedOrFail(doc.dump());
    const MuscleActivation& a = lib.findPose("а")->muscles.at("jaw");
    EXPECT_EQ(a.alpha0, 0.0);
    EXPECT_EQ(a.beta0, -0.5);
    EXPECT_EQ(a.r0, 0.0);
    EXPECT_EQ(lib.defaultDuration, 0.2);
    EXPECT_EQ(lib.pauses.sentence, Pauses{}.sentence);
    EXPECT_EQ(lib.unknown, UnknownPolicy::Skip);
    EXPECT_TRUE(lib.findPose("rest")->muscles.empty());
}

TEST(LibraryIo, SizeLimits) {
    OrderedJson doc = smallJson();
    OrderedJson muscles = OrderedJson::array();
    for (int k = 0; k <= kMaxMuscles; ++k)
        muscles.push_back({{"name", "m" + std::to_string(k)}, {"center", {1, 1}}, {"sigma", 1}});
    doc["muscles"] = muscles;
    doc["poses"] = OrderedJson::array({{{"key", "rest"}}});
    doc["aliases"] = OrderedJson::object();
    EXPECT_EQ(issuesOf(doc.dump()),
              std::vector<std::string>{"/muscles: has 1001 muscles, at most 1000 are allowed"});

    doc = smallJson();
    OrderedJson poses = OrderedJson::array();
    for (int k = 0; k <= kMaxPoses; ++k) poses.push_back({{"key", "p" + std::to_string(k)}});
    doc["poses"] = poses;
    doc["aliases"] = OrderedJson::object();
    EXPECT_EQ(issuesOf(doc.dump()),
              std::vector<std::string>{"/poses: has 10001 poses, at most 10000 are allowed"});

    doc = smallJson();
    doc["head"]["nv"] = 257;
    EXPECT_EQ(
        issuesOf(doc.dump()),
        std::vector<std::string>{"/head/nv: the control net may have at most 256 rows, got 257"});

    // The largest net is fine.
    PoseLibrary big = test::makeTestLibrary(256, 256);
    const LoadResult r = parseLibrary(serializeLibrary(big), "big.json");
    EXPECT_TRUE(r.ok()) << r.formatted();

    const std::string huge(kMaxLibraryFileBytes + 1, ' ');
    EXPECT_EQ(issuesOf(huge),
              std::vector<std::string>{": the file is 67108865 bytes, more than the 64 MiB a pose "
                                       "library may have"});
}

TEST(LibraryIo, StopsCollectingAfterTheIssueCap) {
    PoseLibrary lib = test::makeTestLibrary(16, 16);
    for (Spherical& p : lib.head.rest) p.r = -1.0;
    const LoadResult r = parseLibrary(serializeLibrary(lib), "many.json");
    EXPECT_FALSE(r.ok());
    ASSERT_EQ(r.issues.size(), kMaxLibraryIssues + 1);
    EXPECT_EQ(r.issues.back().message, "too many problems; stopped reporting after 200");
}

TEST(LibraryIo, MissingOrUnreadableFiles) {
    const LoadResult missing = loadLibrary("/nonexistent/ru.json");
    EXPECT_FALSE(missing.ok());
    EXPECT_EQ(missing.formatted(),
              "/nonexistent/ru.json: cannot open: No such file or directory\n");
    const LoadResult dir = loadLibrary(ARTICULA_TEST_DATA);
    EXPECT_EQ(dir.issues.at(0).message, "is a directory, not a pose library file");
}

// Never a crash: every prefix of a valid file, and every value swapped for each JSON type.
TEST(LibraryIo, SurvivesTruncationAndTypeConfusionEverywhere) {
    const std::string text = readFile(smallPath());
    for (std::size_t n = 0; n + 2 < text.size(); n += 7) {  // the last "}" makes it whole
        const LoadResult r = parseLibrary(text.substr(0, n), "cut.json");
        EXPECT_FALSE(r.ok()) << n;
        EXPECT_FALSE(r.issues.empty()) << n;
    }
    const OrderedJson doc = smallJson();
    const OrderedJson replacements[] = {
        nullptr, true, -1, 0.5, "x", OrderedJson::array(), OrderedJson::object()};
    const OrderedJson flat = doc.flatten();
    std::size_t refused = 0;
    for (const auto& [path, value] : flat.items()) {
        for (const OrderedJson& rep : replacements) {
            OrderedJson mutated = doc;
            mutated[OrderedJson::json_pointer(path)] = rep;
            const LoadResult r = parseLibrary(mutated.dump(), "m.json");
            if (!r.ok()) {
                ++refused;
                EXPECT_FALSE(r.issues.empty());
            }
        }
    }
    EXPECT_GT(refused, flat.size() * 4);
}

TEST(LibraryIo, ShippedPosesDirectoryHonoursTheEnvironment) {
    const char* old = std::getenv("ARTICULA_DATA_DIR");
    const std::string saved = old ? old : "";
    ::setenv("ARTICULA_DATA_DIR", "/opt/articula", 1);
    EXPECT_EQ(shippedPosesDir(), "/opt/articula/poses");
    EXPECT_EQ(defaultLibraryPath(), "/opt/articula/poses/ru.json");
    ::unsetenv("ARTICULA_DATA_DIR");
    EXPECT_EQ(std::filesystem::path(shippedPosesDir()), std::filesystem::path(ARTICULA_POSES_DIR));
    if (old) ::setenv("ARTICULA_DATA_DIR", saved.c_str(), 1);
}

TEST(LibraryIo, SaveWritesTheSerializedBytes) {
    const std::string dir = ::testing::TempDir() + "articula_save_test";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/lib.json";
    const PoseLibrary lib = test::makeTestLibrary();
    saveLibrary(lib, path);
    EXPECT_EQ(readFile(path), serializeLibrary(lib));
    const LoadResult back = loadLibrary(path);
    EXPECT_TRUE(back.ok()) << back.formatted();
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace articula
