// The loader and the commands follow the same rules (library_rules.hpp): for every rule, a
// table of boundary values (inside, at the limit, just outside, NaN, +-infinity) is fed to
// the loader (a library file carrying the value) and to the matching command on a Document,
// and both verdicts must equal the rule's. A value a command accepts must also survive a save
// and a load (the edited library is still a valid file).
#include "articula/library/library_rules.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "articula/editing/document.hpp"
#include "articula/editing/library_commands.hpp"
#include "articula/library/library_io.hpp"
#include "library_test_support.hpp"

namespace articula {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kHole = "@@value@@";

// The test library (library_test_support.hpp): muscles jaw (0), corner_left (1) and its twin
// corner_right (2); poses rest (0), а (1), о (2, with jaw {0, -0.3, 0.1, sigma 2.5}), ь (3).
PoseLibrary base() {
    return test::makeTestLibrary();
}

// A number as JSON text, exactly (17 digits); what a file would hold for NaN and infinities
// (JSON has neither: the parser refuses them, as a demanding reader should).
std::string numberLiteral(double x) {
    if (std::isnan(x)) return "NaN";
    if (std::isinf(x)) return x > 0 ? "1e999" : "-1e999";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

// A string as JSON text; bytes that are not UTF-8 are written raw (the parser refuses them).
std::string stringLiteral(const std::string& s) {
    try {
        return nlohmann::json(s).dump();
    } catch (const nlohmann::json::exception&) {
        return "\"" + s + "\"";
    }
}

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

// The library's file with the value at JSON pointer `where` replaced by `literal`.
std::string fileWith(const PoseLibrary& lib, const std::string& where, const std::string& literal) {
    auto doc = nlohmann::ordered_json::parse(serializeLibrary(lib));
    doc[nlohmann::ordered_json::json_pointer(where)] = kHole;
    std::string text = doc.dump(1);
    replaceAll(text, stringLiteral(kHole), literal);
    return text;
}

struct Verdicts {
    bool rule = false, loader = false, command = false;
    std::string loaderIssues, commandWhy;
};

// Loads `file`; pushes `command` on a document of `lib`; when the command runs, the edited
// library must save and load back.
Verdicts verdicts(const std::string& problem, const std::string& file, const PoseLibrary& lib,
                  std::unique_ptr<Command> command) {
    Verdicts v;
    v.rule = problem.empty();
    const LoadResult loaded = parseLibrary(file, "rules.json");
    v.loader = loaded.ok();
    v.loaderIssues = loaded.formatted();
    Document doc(lib);
    v.command = doc.push(std::move(command), &v.commandWhy);
    if (v.command) {
        const LoadResult back = parseLibrary(serializeLibrary(doc.library()), "saved.json");
        EXPECT_TRUE(back.ok()) << "an accepted edit does not load back:\n" << back.formatted();
    }
    return v;
}

void expectAgreement(const Verdicts& v, const std::string& what) {
    EXPECT_EQ(v.loader, v.rule) << what << "\nloader: " << v.loaderIssues;
    EXPECT_EQ(v.command, v.rule) << what << "\ncommand: " << v.commandWhy;
}

// A numeric rule: the values tried are the interesting ones around each limit.
struct NumberCase {
    const char* name;
    std::vector<double> limits;                               // closed or open ends
    std::function<std::string(double)> rule;                  // the rule's verdict
    std::string where;                                        // JSON pointer in the file
    std::function<std::unique_ptr<Command>(double)> command;  // the matching edit
};

std::vector<double> around(const std::vector<double>& limits) {
    std::vector<double> xs = {0.0, -0.0, 0.5, -0.5, 1.0, kNaN, kInf, -kInf, 1e300, -1e300};
    for (double l : limits)
        for (double x : {l, std::nextafter(l, kInf), std::nextafter(l, -kInf), l * 2, l / 2})
            xs.push_back(x);
    return xs;
}

void checkNumberCase(const NumberCase& c) {
    const PoseLibrary lib = base();
    for (double x : around(c.limits)) {
        const Verdicts v =
            verdicts(c.rule(x), fileWith(lib, c.where, numberLiteral(x)), lib, c.command(x));
        expectAgreement(v, std::string(c.name) + " = " + numberLiteral(x));
    }
}

TEST(LibraryRules, TimesAgree) {
    using rules::checkDuration;
    using rules::checkHoldOrPause;
    auto metadata = [](void (*set)(LibraryMetadata&, double)) {
        return [set](double x) {
            LibraryMetadata m = metadataOf(base());
            set(m, x);
            return makeSetLibraryMetadata(m);
        };
    };
    const NumberCase cases[] = {
        {"pose duration",
         {0, 60},
         checkDuration,
         "/poses/2/duration",
         [](double x) { return makeSetPoseDuration("о", x); }},
        {"min hold",
         {0, 60},
         checkHoldOrPause,
         "/poses/2/min_hold",
         [](double x) { return makeSetPoseMinHold("о", x); }},
        {"default duration",
         {0, 60},
         checkDuration,
         "/default_duration",
         metadata([](LibraryMetadata& m, double x) { m.defaultDuration = x; })},
        {"word pause",
         {0, 60},
         checkHoldOrPause,
         "/pauses/word",
         metadata([](LibraryMetadata& m, double x) { m.pauses.word = x; })},
        {"comma pause",
         {0, 60},
         checkHoldOrPause,
         "/pauses/comma",
         metadata([](LibraryMetadata& m, double x) { m.pauses.comma = x; })},
        {"sentence pause",
         {0, 60},
         checkHoldOrPause,
         "/pauses/sentence",
         metadata([](LibraryMetadata& m, double x) { m.pauses.sentence = x; })},
    };
    for (const NumberCase& c : cases) checkNumberCase(c);
}

TEST(LibraryRules, AmplitudesAgree) {
    auto activation = [](void (*set)(MuscleActivation&, double)) {
        return [set](double x) {
            MuscleActivation a{0.0, -0.3, 0.1, 2.5};  // jaw in о
            set(a, x);
            return makeSetActivation("о", "jaw", a);
        };
    };
    const double a = rules::kMaxAngularAmplitude, r = rules::kMaxRadialAmplitude;
    const NumberCase cases[] = {
        {"alpha0",
         {-a, a},
         rules::checkAngularAmplitude,
         "/poses/2/muscles/jaw/alpha0",
         activation([](MuscleActivation& m, double x) { m.alpha0 = x; })},
        {"beta0",
         {-a, a},
         rules::checkAngularAmplitude,
         "/poses/2/muscles/jaw/beta0",
         activation([](MuscleActivation& m, double x) { m.beta0 = x; })},
        {"r0",
         {-r, r},
         rules::checkRadialAmplitude,
         "/poses/2/muscles/jaw/r0",
         activation([](MuscleActivation& m, double x) { m.r0 = x; })},
        {"sigma override",
         {0, rules::kMinSigma, rules::kMaxSigma},
         rules::checkSigma,
         "/poses/2/muscles/jaw/sigma",
         activation([](MuscleActivation& m, double x) { m.sigma = x; })},
    };
    for (const NumberCase& c : cases) checkNumberCase(c);
}

TEST(LibraryRules, MuscleGeometryAgrees) {
    const int nu = 12, nv = 8;  // the test head
    const NumberCase cases[] = {
        {"sigma",
         {0, rules::kMinSigma, rules::kMaxSigma},
         rules::checkSigma,
         "/muscles/0/sigma",
         [](double x) { return makeSetMuscleSigma("jaw", x); }},
        {"centre column",
         {0, double(nu)},
         [](double x) { return rules::checkCentreColumn(x, nu); },
         "/muscles/0/center/0",
         [](double x) { return makeSetMuscleCentre("jaw", x, 2.0); }},
        {"centre row",
         {0, double(nv - 1)},
         [](double x) { return rules::checkCentreRow(x, nv); },
         "/muscles/0/center/1",
         [](double x) { return makeSetMuscleCentre("jaw", 6.0, x); }},
    };
    for (const NumberCase& c : cases) checkNumberCase(c);
}

TEST(LibraryRules, DominanceAgrees) {
    auto dominance = [](void (*set)(Dominance&, double)) {
        return [set](double x) {
            Dominance d{0.8, 10.0, 14.0};  // о's
            set(d, x);
            return makeSetPoseDominance("о", d);
        };
    };
    const NumberCase cases[] = {
        {"strength",
         {0},
         rules::checkDominanceValue,
         "/poses/2/dominance/strength",
         dominance([](Dominance& d, double x) { d.strength = x; })},
        {"rise",
         {0},
         rules::checkDominanceValue,
         "/poses/2/dominance/rise",
         dominance([](Dominance& d, double x) { d.rise = x; })},
        {"decay",
         {0},
         rules::checkDominanceValue,
         "/poses/2/dominance/decay",
         dominance([](Dominance& d, double x) { d.decay = x; })},
    };
    for (const NumberCase& c : cases) checkNumberCase(c);
}

TEST(LibraryRules, ControlPointsAgree) {
    // Control point 3 + 12 * 4 (column 3, row 4) of the test head; files list rows of points.
    const PoseLibrary lib = base();
    const Spherical p = lib.head.at(3, 4);
    const double pole = rules::kPi / 2;
    auto point = [](std::function<Spherical(double)> make) {
        return [make](double x) { return makeSetControlPoints({{3 + 12 * 4, make(x)}}); };
    };
    const NumberCase cases[] = {
        {"alpha",
         {-rules::kPi, rules::kPi},
         rules::checkLongitude,
         "/head/net/4/3/0",
         point([p](double x) {
             return Spherical{x, p.beta, p.r};
         })},
        {"beta",
         {-pole, pole, pole + rules::kPoleTolerance, -pole - rules::kPoleTolerance,
          pole + 2 * rules::kPoleTolerance},
         rules::checkLatitude,
         "/head/net/4/3/1",
         point([p](double x) {
             return Spherical{p.alpha, x, p.r};
         })},
        {"r",
         {0, rules::kMinRadius, rules::kMaxRadius},
         rules::checkRadius,
         "/head/net/4/3/2",
         point([p](double x) {
             return Spherical{p.alpha, p.beta, x};
         })},
    };
    for (const NumberCase& c : cases) checkNumberCase(c);
}

TEST(LibraryRules, MaskIndicesAgree) {
    const int nu = 12, nv = 8;
    // jaw's rows are [0, 3]; corner_left's columns [6, 9] (they may wrap: first > last).
    for (long long k : {-1LL, 0LL, 1LL, 3LL, 4LL, 7LL, 8LL, 11LL, 12LL, 255LL, 256LL}) {
        const PoseLibrary lib = base();
        const std::string n = std::to_string(k);
        {
            MuscleMask m;
            m.rows = {int(k), 3};
            const std::string problem = rules::checkMaskIndex(k, nv).empty()
                                            ? rules::checkMaskRowOrder(int(k), 3)
                                            : rules::checkMaskIndex(k, nv);
            expectAgreement(verdicts(problem, fileWith(lib, "/muscles/0/mask/rows/0", n), lib,
                                     makeSetMuscleMask("jaw", m)),
                            "first row " + n);
        }
        {
            MuscleMask m;
            m.columns = {6, int(k)};
            expectAgreement(verdicts(rules::checkMaskIndex(k, nu),
                                     fileWith(lib, "/muscles/1/mask/columns/1", n), lib,
                                     makeSetMuscleMask("corner_left", m)),
                            "last column " + n);
        }
    }
}

// Names: inside, at and beyond the length limit, spaces, control characters, bad UTF-8.
std::vector<std::string> names() {
    return {"x",
            "ж",
            "a b",
            "",
            " x",
            "x ",
            "a\tb",
            "a\nb",
            std::string("a\x7f", 2),
            "\xff",
            "\xd0",  // a cut two-byte sequence
            std::string(rules::kMaxNameLength, 'k'),
            std::string(rules::kMaxNameLength + 1, 'k'),
            [] {  // two-byte letters: the limit counts characters, not bytes
                std::string s;
                for (std::size_t k = 0; k < rules::kMaxNameLength; ++k) s += "ж";
                return s;
            }(),
            [] {
                std::string s;
                for (std::size_t k = 0; k <= rules::kMaxNameLength; ++k) s += "ж";
                return s;
            }()};
}

std::string printable(const std::string& s) {
    return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

TEST(LibraryRules, PoseKeysAgree) {
    for (const std::string& key : names()) {
        const PoseLibrary lib = base();
        expectAgreement(
            verdicts(rules::checkName(key), fileWith(lib, "/poses/2/key", stringLiteral(key)), lib,
                     makeRenamePose("о", key)),
            "pose key " + printable(key));
    }
}

TEST(LibraryRules, MuscleNamesAgree) {
    for (const std::string& name : names()) {
        PoseLibrary lib = base();
        // The file: every mention of "jaw" (its muscle, its pose entries) renamed.
        PoseLibrary renamed = lib;
        renamed.muscles[0].name = kHole;
        for (Pose& p : renamed.poses)
            if (auto it = p.muscles.find("jaw"); it != p.muscles.end()) {
                p.muscles[kHole] = it->second;
                p.muscles.erase(it);
            }
        std::string file = serializeLibrary(renamed);
        replaceAll(file, stringLiteral(kHole), stringLiteral(name));
        expectAgreement(verdicts(rules::checkName(name), file, lib, makeRenameMuscle("jaw", name)),
                        "muscle name " + printable(name));
    }
}

TEST(LibraryRules, AliasLettersAgree) {
    for (const std::string& letter : names()) {
        const PoseLibrary lib = base();
        PoseLibrary withAlias = lib;
        withAlias.aliases[kHole] = "о";
        std::string file = serializeLibrary(withAlias);
        replaceAll(file, stringLiteral(kHole), stringLiteral(letter));
        expectAgreement(verdicts(rules::checkName(letter), file, lib, makeSetAlias(letter, "о")),
                        "alias " + printable(letter));
    }
}

TEST(LibraryRules, LanguagesAgree) {
    for (const std::string tag : {"", "ru", "en-GB", "zh-Hant-TW", "x", "russian language", "ru-",
                                  "-ru", "abcdefghi", "en-abcdefghi", "en-GB-1", "r1"}) {
        const PoseLibrary lib = base();
        LibraryMetadata m = metadataOf(lib);
        m.language = tag;
        expectAgreement(
            verdicts(rules::checkLanguage(tag), fileWith(lib, "/language", stringLiteral(tag)), lib,
                     makeSetLibraryMetadata(m)),
            "language " + printable(tag));
    }
}

TEST(LibraryRules, TextsAgree) {
    // Free text takes anything a file can hold: valid UTF-8.
    for (const std::string text : {"", "open \"a\"", "ж\tж\n", "\xff", "ok\xd0"}) {
        const PoseLibrary lib = base();
        expectAgreement(
            verdicts(rules::checkText(text), fileWith(lib, "/poses/2/label", stringLiteral(text)),
                     lib, makeSetPoseLabel("о", text)),
            "label " + printable(text));
        expectAgreement(verdicts(rules::checkText(text),
                                 fileWith(lib, "/muscles/0/description", stringLiteral(text)), lib,
                                 makeSetMuscleDescription("jaw", text)),
                        "description " + printable(text));
        LibraryMetadata m = metadataOf(lib);
        m.author = text;
        expectAgreement(
            verdicts(rules::checkText(text), fileWith(lib, "/author", stringLiteral(text)), lib,
                     makeSetLibraryMetadata(m)),
            "author " + printable(text));
    }
}

TEST(LibraryRules, CountsAgree) {
    // n muscles in a file; adding the n-th muscle to a library of n - 1.
    for (int n : {rules::kMaxMuscles - 1, rules::kMaxMuscles, rules::kMaxMuscles + 1}) {
        PoseLibrary lib = base();
        while (int(lib.muscles.size()) < n - 1)
            lib.muscles.push_back({"m" + std::to_string(lib.muscles.size()), "", 1, 1, 1, {}, ""});
        PoseLibrary full = lib;
        const Muscle extra{"extra", "", 1, 1, 1, {}, ""};
        full.muscles.push_back(extra);
        expectAgreement(verdicts(rules::checkMuscleCount(std::size_t(n)), serializeLibrary(full),
                                 lib, makeAddMuscle(extra)),
                        std::to_string(n) + " muscles");
    }
    for (int n : {rules::kMaxPoses, rules::kMaxPoses + 1}) {
        PoseLibrary lib = base();
        while (int(lib.poses.size()) < n - 1) {
            Pose p;
            p.key = "p" + std::to_string(lib.poses.size());
            lib.poses.push_back(p);
        }
        PoseLibrary full = lib;
        Pose extra;
        extra.key = "extra";
        full.poses.push_back(extra);
        expectAgreement(verdicts(rules::checkPoseCount(std::size_t(n)), serializeLibrary(full), lib,
                                 makeAddPose(extra)),
                        std::to_string(n) + " poses");
    }
}

// The rules themselves at their limits (the tables above take the verdicts from them).
TEST(LibraryRules, LimitsAreWhereTheFormatSays) {
    EXPECT_EQ(rules::checkDuration(60), "");
    EXPECT_EQ(rules::checkDuration(std::nextafter(60.0, kInf)),
              "must be at most 60 seconds, got 60.00000000000001");  // not "got 60"
    EXPECT_EQ(rules::checkCentreColumn(std::nextafter(-0.0, -kInf), 8),
              "must be in [0, 8), got -4.94065646e-324");
    EXPECT_EQ(rules::checkSigma(std::nextafter(256.0, kInf)),
              "must be at most 256 grid steps, got 256.00000000000006");
    EXPECT_EQ(rules::checkDuration(0), "must be > 0 seconds, got 0");
    EXPECT_EQ(rules::checkDuration(5e-324), "");
    EXPECT_EQ(rules::checkHoldOrPause(0), "");
    EXPECT_EQ(rules::checkHoldOrPause(-0.1), "must be >= 0 seconds, got -0.1");
    EXPECT_EQ(rules::checkDuration(kNaN), "must be a finite number");
    EXPECT_EQ(rules::checkAngularAmplitude(-20), "");
    EXPECT_EQ(rules::checkAngularAmplitude(20.5), "must be in [-20, 20], got 20.5");
    EXPECT_EQ(rules::checkRadialAmplitude(-6.5), "must be in [-6, 6], got -6.5");
    EXPECT_EQ(rules::checkRadialAmplitude(kInf), "must be a finite number");
    EXPECT_EQ(rules::checkSigma(0), "must be > 0, got 0");
    EXPECT_EQ(rules::checkSigma(0.001), "must be at least 0.01 grid steps, got 0.001");
    EXPECT_EQ(rules::checkSigma(300), "must be at most 256 grid steps, got 300");
    EXPECT_EQ(rules::checkCentreColumn(8, 8), "must be in [0, 8), got 8");
    EXPECT_EQ(rules::checkCentreRow(4.5, 5), "must be in [0, 4], got 4.5");
    EXPECT_EQ(rules::checkName(" x"), "must not start or end with a space, got \" x\"");
    EXPECT_EQ(rules::checkName(std::string(129, 'k')),
              "must be at most 128 characters long, got 129");
    EXPECT_EQ(rules::checkName("\xff"), "must be valid UTF-8");
    EXPECT_EQ(rules::checkMuscleCount(1001), "has 1001 muscles, at most 1000 are allowed");
    EXPECT_EQ(rules::checkLatitude(rules::kPi / 2 + 2e-8),
              "must be in [-pi/2, pi/2], got 1.57079635");
    EXPECT_EQ(rules::sentence("The duration", rules::checkDuration(-1)),
              "The duration must be > 0 seconds, got -1.");
}

}  // namespace
}  // namespace articula
