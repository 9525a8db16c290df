// Sharing poses: merge with keep/replace, muscles brought along, retargeting onto a head.
#include "articula/library/library_merge.hpp"

#include <gtest/gtest.h>

#include "articula/head/muscle_field.hpp"
#include "articula/library/library_io.hpp"
#include "library_test_support.hpp"

namespace articula {
namespace {

// Another animator's library on the same grid: its own "а", a new "п" using a lip muscle
// (with a mirror) the test library does not have.
PoseLibrary colleagueLibrary() {
    PoseLibrary lib = test::makeTestLibrary();
    lib.name = "colleague";
    lib.muscles.push_back({"lip_press", "", 7.0, 4.0, 1.2, {}, ""});
    lib.muscles.push_back({"lip_press_r", "", 0.0, 0.0, 1.0, {}, "lip_press"});
    lib.muscles.push_back({"unused", "", 1.0, 1.0, 1.0, {}, ""});
    lib.findPose("а")->muscles["jaw"].beta0 = -0.9;
    Pose p;
    p.key = "п";
    p.muscles["lip_press"] = {0.0, 0.05, -0.02, std::nullopt};
    lib.poses.push_back(p);
    return lib;
}

bool validates(const PoseLibrary& lib) {
    const LoadResult r = parseLibrary(serializeLibrary(lib), "merged.json");
    EXPECT_TRUE(r.ok()) << r.formatted();
    return r.ok();
}

TEST(LibraryMerge, KeepAddsNewPosesAndTheMusclesTheyUse) {
    PoseLibrary into = test::makeTestLibrary();
    const MergeReport r = mergePoses(into, colleagueLibrary(), MergeConflict::Keep);
    EXPECT_TRUE(r.errors.empty());
    EXPECT_EQ(r.added, std::vector<std::string>{"п"});
    EXPECT_EQ(r.kept, (std::vector<std::string>{"rest", "а", "о", "ь"}));
    EXPECT_TRUE(r.replaced.empty());
    EXPECT_EQ(r.musclesAdded, (std::vector<std::string>{"lip_press", "lip_press_r"}));
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_EQ(into.findPose("а")->muscles.at("jaw").beta0, -0.6);  // kept
    ASSERT_NE(into.findPose("п"), nullptr);
    EXPECT_EQ(into.muscleIndex("unused"), -1);
    EXPECT_EQ(into.name, "test library");
    EXPECT_TRUE(validates(into));
    // The imported pose moves the face exactly as it did in its own library.
    const PoseLibrary from = colleagueLibrary();
    const auto here = poseDisplacement(into, *into.findPose("п"));
    const auto there = poseDisplacement(from, *from.findPose("п"));
    for (std::size_t k = 0; k < here.size(); ++k) EXPECT_DOUBLE_EQ(here[k].r, there[k].r);
}

TEST(LibraryMerge, ReplaceOverwritesConflictingPoses) {
    PoseLibrary into = test::makeTestLibrary();
    const MergeReport r = mergePoses(into, colleagueLibrary(), MergeConflict::Replace);
    EXPECT_EQ(r.replaced, (std::vector<std::string>{"rest", "а", "о", "ь"}));
    EXPECT_TRUE(r.kept.empty());
    EXPECT_EQ(into.findPose("а")->muscles.at("jaw").beta0, -0.9);
    EXPECT_EQ(into.poses.size(), 5u);
    EXPECT_EQ(into.poses[1].key, "а");  // replaced in place, order kept
}

TEST(LibraryMerge, ReportsSameNamedMusclesThatDiffer) {
    PoseLibrary into = test::makeTestLibrary();
    PoseLibrary from = colleagueLibrary();
    from.muscles[0].centerI = 5.0;  // jaw
    const MergeReport r = mergePoses(into, from, MergeConflict::Keep);
    EXPECT_TRUE(r.errors.empty());
    EXPECT_EQ(r.warnings, std::vector<std::string>{
                              "muscle \"jaw\" differs (centre (6, 2) here, (5, 2) in the imported "
                              "library); the imported poses use this library's definition"});
    EXPECT_EQ(into.muscles[0].centerI, 6.0);
}

TEST(LibraryMerge, DifferentNetSizesAreRefusedAndNothingChanges) {
    PoseLibrary into = test::makeTestLibrary(12, 8);
    const std::string before = serializeLibrary(into);
    const MergeReport r = mergePoses(into, test::makeTestLibrary(10, 8), MergeConflict::Replace);
    EXPECT_EQ(r.errors, std::vector<std::string>{
                            "the control nets differ in size: 12x8 here, 10x8 in the imported "
                            "library (poses act on the control grid)"});
    EXPECT_TRUE(r.added.empty());
    EXPECT_EQ(serializeLibrary(into), before);
}

TEST(LibraryMerge, APoseUsingAnUndefinedMuscleIsAnError) {
    PoseLibrary into = test::makeTestLibrary();
    PoseLibrary from = colleagueLibrary();
    from.findPose("п")->muscles["ghost"] = {};
    const std::string before = serializeLibrary(into);
    const MergeReport r = mergePoses(into, from, MergeConflict::Keep);
    EXPECT_EQ(r.errors, std::vector<std::string>{
                            "imported pose \"п\" uses muscle \"ghost\" that the imported library "
                            "does not define"});
    EXPECT_EQ(serializeLibrary(into), before);
}

TEST(LibraryMerge, RetargetSwapsTheHeadAndKeepsThePoses) {
    const PoseLibrary lib = test::makeTestLibrary(12, 8);
    HeadModel bigger = test::makeSphereHead(12, 8, 3, 3);
    for (Spherical& p : bigger.rest) p.r *= 2.0;
    const PoseLibrary moved = retarget(lib, bigger);
    EXPECT_EQ(moved.head.spec, bigger.spec);
    EXPECT_EQ(moved.head.rest[20].r, bigger.rest[20].r);
    EXPECT_EQ(serializeLibrary(PoseLibrary{moved}).find("\"order\": [3, 3]") != std::string::npos,
              true);
    ASSERT_EQ(moved.poses.size(), lib.poses.size());
    // Displacements are defined on the grid, so they are the same on the new head.
    const auto d0 = poseDisplacement(lib, lib.poses[1]);
    const auto d1 = poseDisplacement(moved, moved.poses[1]);
    for (std::size_t k = 0; k < d0.size(); ++k) EXPECT_EQ(d0[k].beta, d1[k].beta);
    try {
        retarget(lib, test::makeSphereHead(12, 9));
        FAIL() << "expected invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(),
                     "cannot retarget: the library's control net is 12x8 but the new head's is "
                     "12x9 (poses act on the control grid)");
    }
}

}  // namespace
}  // namespace articula
