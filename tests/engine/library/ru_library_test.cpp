// The shipped Russian library (poses/ru.json): complete, canonical, on the default head, and
// articulated as issue 3 item 7 asks, measured with MouthMeter on each pose's deformed net.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <sstream>
#include <string>

#include "articula/head/mouth_metrics.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/io/utf8.hpp"
#include "articula/library/library_io.hpp"
#include "articula/surface/bspline_surface.hpp"

namespace articula {
namespace {

const std::string kPath = std::string(ARTICULA_POSES_DIR) + "/ru.json";
const char* const kAlphabet = "абвгдеёжзийклмнопрстуфхцчшщъыьэюя";

const PoseLibrary& ru() {
    static const PoseLibrary lib = [] {
        const LoadResult r = loadLibrary(kPath);
        if (!r.ok()) throw std::runtime_error(r.formatted());
        return *r.library;
    }();
    return lib;
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

std::vector<std::string> letters() {
    std::vector<std::string> out;
    const std::string text = kAlphabet;
    for (const CodePoint& c : decodeUtf8(text).codePoints)
        out.push_back(text.substr(c.offset, c.length));
    return out;
}

// Landmark positions of a net.
struct Lips {
    glm::dvec3 upper, lower, upperInner, lowerInner, left, right;
};

Lips lipsOf(const PoseLibrary& lib, const std::vector<glm::dvec3>& net) {
    const BSplineSurface s(lib.head.spec, net);
    auto at = [&](const char* name) {
        const Landmark* l = lib.head.findLandmark(name);
        return s.evaluate(l->u, l->v).position;
    };
    return {at(landmark::kUpperLip),        at(landmark::kLowerLip),
            at(landmark::kUpperLipInner),   at(landmark::kLowerLipInner),
            at(landmark::kMouthCornerLeft), at(landmark::kMouthCornerRight)};
}

const Pose& pose(const std::string& key) {
    const Pose* p = ru().findPose(key);
    if (!p) throw std::runtime_error("ru.json has no pose " + key);
    return *p;
}

MouthMetrics measure(const std::string& key) {
    static const MouthMeter meter(ru().head);
    return meter.measure(deformedNet(ru(), pose(key)));
}

MouthMetrics rest() {
    return MouthMeter(ru().head).rest();
}

Lips lips(const std::string& key) {
    return lipsOf(ru(), deformedNet(ru(), pose(key)));
}
Lips restLips() {
    return lipsOf(ru(), toCartesian(ru().head.rest));
}

TEST(RuLibrary, LoadsWithoutIssues) {
    const LoadResult r = loadLibrary(kPath);
    ASSERT_TRUE(r.ok()) << r.formatted();
    EXPECT_TRUE(r.issues.empty()) << r.formatted();
}

// "" when equal, else the first line that differs (the file is 60 kB: do not print it all).
std::string firstDifference(const std::string& a, const std::string& b) {
    if (a == b) return "";
    std::istringstream sa(a), sb(b);
    std::string la, lb;
    for (int line = 1;; ++line) {
        const bool ha = static_cast<bool>(std::getline(sa, la));
        const bool hb = static_cast<bool>(std::getline(sb, lb));
        if (!ha || !hb || la != lb)
            return "line " + std::to_string(line) +
                   ":\n  saved: " + (ha ? la.substr(0, 200) : "<end>") +
                   "\n  file:  " + (hb ? lb.substr(0, 200) : "<end>");
    }
}

TEST(RuLibrary, SaveIsByteIdenticalToTheFile) {
    const std::string diff = firstDifference(serializeLibrary(ru()), readBytes(kPath));
    EXPECT_EQ(diff, "") << "poses/ru.json is not in canonical form; regenerate it with "
                           "articula-make-ru-library write poses/ru.json";
}

TEST(RuLibrary, Metadata) {
    const PoseLibrary& lib = ru();
    EXPECT_EQ(lib.name, "Russian (default head)");
    EXPECT_EQ(lib.language, "ru");
    EXPECT_EQ(lib.alphabet, kAlphabet);
    EXPECT_EQ(lib.author, "articula");
    EXPECT_EQ(lib.license, "CC0-1.0");
    EXPECT_DOUBLE_EQ(lib.defaultDuration, 0.2);
    EXPECT_EQ(lib.unknown, UnknownPolicy::Skip);
    EXPECT_TRUE(lib.aliases.empty()) << "every letter has a pose of its own";
}

TEST(RuLibrary, HeadIsTheEngineDefaultHead) {
    const HeadModel def = makeDefaultHead();
    const HeadModel& head = ru().head;
    ASSERT_EQ(head.spec, def.spec);
    ASSERT_EQ(head.rest.size(), def.rest.size());
    // The file keeps 9 significant digits.
    for (std::size_t k = 0; k < def.rest.size(); ++k) {
        const glm::dvec3 a = toCartesian(head.rest[k]), b = toCartesian(def.rest[k]);
        ASSERT_LT(glm::distance(a, b), 1e-7) << "control point " << k;
    }
    ASSERT_EQ(head.landmarks.size(), def.landmarks.size());
    for (std::size_t k = 0; k < def.landmarks.size(); ++k) {
        EXPECT_EQ(head.landmarks[k].name, def.landmarks[k].name);
        EXPECT_NEAR(head.landmarks[k].u, def.landmarks[k].u, 1e-8);
        EXPECT_NEAR(head.landmarks[k].v, def.landmarks[k].v, 1e-8);
    }
}

TEST(RuLibrary, EveryLetterAndRestHaveAPose) {
    const auto all = letters();
    ASSERT_EQ(all.size(), 33u);
    for (const std::string& l : all) EXPECT_NE(ru().findPose(l), nullptr) << l;
    const Pose* r = ru().findPose(kRestPoseKey);
    ASSERT_NE(r, nullptr);
    EXPECT_TRUE(r->muscles.empty());
    EXPECT_EQ(ru().poses.size(), 34u) << "33 letters and rest, nothing else";
}

TEST(RuLibrary, RestPoseMeasuresAsTheRestNet) {
    const MouthMetrics m = measure(kRestPoseKey), r = rest();
    EXPECT_DOUBLE_EQ(m.open, r.open);
    EXPECT_DOUBLE_EQ(m.width, r.width);
    EXPECT_DOUBLE_EQ(m.protrusion, 0.0);
}

TEST(RuLibrary, SoftAndHardSignsKeepThePreviousShape) {
    for (const char* key : {"ь", "ъ"}) {
        const Pose& p = pose(key);
        EXPECT_TRUE(p.keepsPrevious) << key;
        EXPECT_TRUE(p.muscles.empty()) << key;
    }
    // No other pose keeps the previous shape.
    for (const Pose& p : ru().poses)
        if (p.key != "ь" && p.key != "ъ") {
            EXPECT_FALSE(p.keepsPrevious) << p.key;
        }
}

// Bilabials: the lips' contact edges close to under half the rest gap (the rest lips of the
// default head are already nearly together, open ~0.028), without passing through each other.
TEST(RuLibrary, BilabialsCloseTheLips) {
    const double restOpen = rest().open;
    for (const char* key : {"п", "б", "м"}) {
        EXPECT_LT(measure(key).open, 0.5 * restOpen) << key;
        const Lips l = lips(key);
        EXPECT_LE(l.lowerInner.y, l.upperInner.y + 1e-3) << key << ": the lips cross";
        ASSERT_TRUE(pose(key).dominance.has_value()) << key;
        EXPECT_GE(pose(key).dominance->strength, 1.5) << key << ": closures must show";
    }
}

TEST(RuLibrary, OpenVowelOpensTheJawMost) {
    const double a = measure("а").open;
    EXPECT_GT(a, 4.0 * rest().open);
    for (const Pose& p : ru().poses)
        if (p.key != "а") {
            EXPECT_LT(measure(p.key).open, a) << p.key;
        }
}

TEST(RuLibrary, RoundedVowelsNarrowAndProtrude) {
    const MouthMetrics r = rest(), o = measure("о"), u = measure("у");
    EXPECT_LT(o.width, 0.9 * r.width);
    EXPECT_LT(u.width, o.width) << "у is narrower than о";
    EXPECT_GT(o.protrusion, 0.01);
    EXPECT_GT(u.protrusion, o.protrusion) << "у protrudes more than о";
}

TEST(RuLibrary, FrontVowelsSpreadTheLips) {
    const MouthMetrics r = rest();
    for (const char* key : {"и", "ы", "е", "э"})
        EXPECT_GT(measure(key).width, 1.05 * r.width) << key;
    EXPECT_GT(measure("и").width, measure("ы").width) << "и spreads most";
    EXPECT_GT(measure("и").width, measure("е").width) << "и spreads most";
    EXPECT_GT(measure("э").open, measure("и").open) << "э is more open than и";
}

// Labiodentals: the lower lip rises and its contact edge goes in behind the upper lip's, the
// opening between them stays small.
TEST(RuLibrary, LabiodentalsTuckTheLowerLipUnderTheUpper) {
    const Lips r = restLips();
    for (const char* key : {"в", "ф"}) {
        const Lips l = lips(key);
        EXPECT_GT(l.lower.y - r.lower.y, 0.02) << key << ": lower lip raised";
        EXPECT_LT(l.lowerInner.z, l.upperInner.z - 0.01) << key << ": lower lip behind the upper";
        EXPECT_LT(measure(key).open, rest().open) << key;
        EXPECT_LT(measure(key).open, 0.25 * measure("а").open) << key;
    }
}

// я ю ё are the j-glide + а у о: each is nearer to its vowel than to the other two.
TEST(RuLibrary, IotatedVowelsFollowTheirVowels) {
    auto distance = [](const MouthMetrics& a, const MouthMetrics& b) {
        return std::hypot(a.open - b.open, a.width - b.width, a.protrusion - b.protrusion);
    };
    const std::map<std::string, std::string> base = {{"я", "а"}, {"ю", "у"}, {"ё", "о"}};
    for (const auto& [iotated, vowel] : base) {
        const MouthMetrics m = measure(iotated);
        for (const char* other : {"а", "у", "о"})
            if (other != vowel) {
                EXPECT_LT(distance(m, measure(vowel)), distance(m, measure(other)))
                    << iotated << " is nearer to " << other << " than to " << vowel;
            }
    }
    EXPECT_GT(measure("ю").protrusion, 0.0);
    EXPECT_LT(measure("ю").width, rest().width);
    EXPECT_GT(measure("ё").protrusion, 0.0);
    EXPECT_LT(measure("ё").width, rest().width);
}

TEST(RuLibrary, ConsonantsArePlausible) {
    const MouthMetrics r = rest();
    const double a = measure("а").open;
    // Post-alveolars round and push the lips out a little (less than у).
    for (const char* key : {"ш", "щ", "ж", "ч"}) {
        const MouthMetrics m = measure(key);
        EXPECT_GT(m.protrusion, 0.005) << key;
        EXPECT_LT(m.width, r.width) << key;
        EXPECT_LT(m.protrusion, measure("у").protrusion) << key;
    }
    // Tongue consonants: slightly open, well short of а.
    for (const char* key : {"т", "д", "н", "л", "с", "з", "ц", "р", "к", "г", "х"}) {
        const MouthMetrics m = measure(key);
        EXPECT_GT(m.open, r.open) << key;
        EXPECT_LT(m.open, 0.6 * a) << key;
    }
    // Velars are more open than dentals; й spreads a little.
    EXPECT_GT(measure("к").open, measure("т").open);
    EXPECT_GT(measure("й").width, r.width);
}

// The left and right corners are mirrors, so every pose is symmetric about the midline.
TEST(RuLibrary, EveryPoseIsSymmetric) {
    for (const Pose& p : ru().poses) {
        const Lips l = lips(p.key);
        EXPECT_NEAR(l.left.x, -l.right.x, 1e-9) << p.key;
        EXPECT_NEAR(l.left.y, l.right.y, 1e-9) << p.key;
        EXPECT_NEAR(l.upper.x, 0.0, 1e-9) << p.key;
        EXPECT_NEAR(l.lower.x, 0.0, 1e-9) << p.key;
    }
}

// A muscle centred on one lip barely moves the other: alone, at strong amplitudes, each lip
// muscle moves the other lip's landmarks (outer middle and contact edge) by < 10% of its own.
TEST(RuLibrary, ALipMuscleBarelyMovesTheOtherLip) {
    const Lips r = restLips();
    struct Case {
        const char* muscle;
        bool lower;  // centred on the lower lip
    };
    for (const Case c :
         {Case{"lower_lip", true}, Case{"lower_lip_tuck", true}, Case{"upper_lip", false}}) {
        ASSERT_GE(ru().muscleIndex(c.muscle), 0) << c.muscle;
        Pose p;
        p.key = std::string("only_") + c.muscle;
        p.muscles[c.muscle] = {0.0, 0.3, 0.3, {}};
        const Lips l = lipsOf(ru(), deformedNet(ru(), p));
        const double lowerMoved =
            std::max(glm::distance(l.lower, r.lower), glm::distance(l.lowerInner, r.lowerInner));
        const double upperMoved =
            std::max(glm::distance(l.upper, r.upper), glm::distance(l.upperInner, r.upperInner));
        const double own = c.lower ? lowerMoved : upperMoved;
        const double other = c.lower ? upperMoved : lowerMoved;
        EXPECT_GT(own, 0.01) << c.muscle << " moves its own lip";
        EXPECT_LT(other, 0.1 * own) << c.muscle;
        // The rows masks cut the other lip's control rows out entirely.
        EXPECT_LT(other, 1e-12) << c.muscle << ": its mask should leave the other lip alone";
    }
}

}  // namespace
}  // namespace articula
