// Which letters of the alphabet have a pose (pose_coverage.hpp).
#include "articula/library/pose_coverage.hpp"

#include <gtest/gtest.h>

#include "editing_test_library.hpp"

namespace articula {
namespace {

using Source = LetterCoverage::Source;

TEST(PoseCoverage, PosesAliasesAndMissingLetters) {
    PoseLibrary lib = testing::editingTestLibrary();  // poses rest а о ь, alias ё -> о
    lib.alphabet = "аБоёь вa";
    Pose b;
    b.key = "б";
    lib.poses.push_back(b);
    lib.aliases["в"] = "б";
    const PoseCoverage c = poseCoverage(lib);
    ASSERT_EQ(c.total(), 7);  // а б о ё ь в a (the space skipped)
    const std::vector<std::pair<std::string, Source>> expected = {
        {"а", Source::Pose}, {"б", Source::Pose},  {"о", Source::Pose},   {"ё", Source::Alias},
        {"ь", Source::Pose}, {"в", Source::Alias}, {"a", Source::Missing}};
    for (std::size_t k = 0; k < expected.size(); ++k) {
        EXPECT_EQ(c.letters[k].letter, expected[k].first) << k;
        EXPECT_EQ(c.letters[k].source, expected[k].second) << k;
    }
    EXPECT_EQ(c.letters[3].poseKey, "о");
    EXPECT_EQ(c.letters[1].poseKey, "б");
    EXPECT_EQ(c.letters[6].poseKey, "");
    EXPECT_EQ(c.covered, 6);
}

TEST(PoseCoverage, FoldsCaseDeduplicatesAndIgnoresRest) {
    PoseLibrary lib = testing::editingTestLibrary();
    lib.alphabet = "АаОоrest\tЯ";
    lib.poses[1].key = "А";  // a key in upper case still covers а
    const PoseCoverage c = poseCoverage(lib);
    ASSERT_EQ(c.total(), 7);  // а о r e s t я
    EXPECT_EQ(c.letters[0].letter, "а");
    EXPECT_EQ(c.letters[0].source, Source::Pose);
    EXPECT_EQ(c.letters[0].poseKey, "А");
    for (int k = 2; k < 6; ++k)
        EXPECT_EQ(c.letters[k].source, Source::Missing) << c.letters[k].letter;
    EXPECT_EQ(c.letters[6].letter, "я");
    EXPECT_EQ(c.covered, 2);
}

TEST(PoseCoverage, AliasToAMissingPoseIsMissingAndBadBytesAreSkipped) {
    PoseLibrary lib = testing::editingTestLibrary();
    lib.aliases["ж"] = "nope";
    lib.alphabet = std::string("ж\xff") + "а";
    const PoseCoverage c = poseCoverage(lib);
    ASSERT_EQ(c.total(), 2);
    EXPECT_EQ(c.letters[0].source, Source::Missing);
    EXPECT_EQ(c.letters[1].source, Source::Pose);
    lib.alphabet.clear();
    EXPECT_EQ(poseCoverage(lib).total(), 0);
}

}  // namespace
}  // namespace articula
