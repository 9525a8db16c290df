#include "articula/editing/library_commands.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "articula/editing/undo_stack.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/library/library_io.hpp"
#include "editing_test_library.hpp"

namespace articula {
namespace {

using testing::editingTestLibrary;
using testing::expectSameLibrary;
using testing::kTestPi;

// Runs `command` through an UndoStack on a copy of `original` and checks that it changes the
// library, leaves a library that loads back without errors, that undo restores the original
// exactly and redo the edited state exactly. Returns the edited library.
PoseLibrary checkApplyRevert(const PoseLibrary& original, std::unique_ptr<Command> command) {
    PoseLibrary lib = original;
    UndoStack stack;
    std::string why;
    EXPECT_TRUE(stack.push(lib, std::move(command), &why)) << why;
    const PoseLibrary after = lib;
    EXPECT_NE(serializeLibrary(after), serializeLibrary(original)) << "the command changed nothing";
    const LoadResult reread = parseLibrary(serializeLibrary(after), "after.json");
    EXPECT_TRUE(reread.ok()) << reread.formatted();
    EXPECT_TRUE(stack.undo(lib));
    expectSameLibrary(lib, original);
    EXPECT_TRUE(stack.redo(lib));
    expectSameLibrary(lib, after);
    EXPECT_TRUE(stack.undo(lib));
    expectSameLibrary(lib, original);
    return after;
}

// The reason `command` refuses to run on `lib` ("" when it would run).
std::string refusal(const PoseLibrary& lib, const std::unique_ptr<Command>& command) {
    std::string why;
    if (command->canRun(lib, &why)) return "";
    EXPECT_FALSE(why.empty());
    return why;
}

MuscleActivation act(double a, double b, double r) {
    return {a, b, r, {}};
}

TEST(LibraryCommands, TestLibraryIsValid) {
    const LoadResult r = parseLibrary(serializeLibrary(editingTestLibrary()), "test.json");
    EXPECT_TRUE(r.ok()) << r.formatted();
}

// ---- activations ----

TEST(SetActivation, AppliesAndReverts) {
    const PoseLibrary lib = editingTestLibrary();
    PoseLibrary after =
        checkApplyRevert(lib, makeSetActivation("а", "jaw", {0.1, -0.5, 0.02, 1.2}));
    const MuscleActivation& a = after.findPose("а")->muscles.at("jaw");
    EXPECT_EQ(a.alpha0, 0.1);
    EXPECT_EQ(a.beta0, -0.5);
    EXPECT_EQ(a.r0, 0.02);
    EXPECT_EQ(a.sigma, 1.2);
    // A muscle that was at rest in the pose: revert removes the entry again.
    after = checkApplyRevert(lib, makeSetActivation("о", "brow", act(0, 0.05, 0)));
    EXPECT_EQ(after.findPose("о")->muscles.at("brow").beta0, 0.05);
}

TEST(SetActivation, Refusals) {
    const PoseLibrary lib = editingTestLibrary();
    EXPECT_EQ(refusal(lib, makeSetActivation("б", "jaw", act(0, 0, 0))),
              "There is no pose \"б\" in the library.");
    EXPECT_EQ(refusal(lib, makeSetActivation("а", "lip", act(0, 0, 0))),
              "There is no muscle \"lip\" in the library.");
    EXPECT_EQ(refusal(lib, makeSetActivation("а", "corner_R", act(0.1, 0, 0))),
              "Muscle \"corner_R\" mirrors \"corner_L\", which defines its amplitudes: edit "
              "\"corner_L\" instead.");
    EXPECT_EQ(refusal(lib, makeSetActivation("а", "jaw", act(NAN, 0, 0))),
              "alpha0 must be a finite number.");
    EXPECT_EQ(refusal(lib, makeSetActivation("а", "jaw", {0, 0, 0, -1.0})),
              "The sigma override must be > 0, got -1.");
    EXPECT_NE(
        refusal(lib, makeSetActivation("ь", "jaw", act(0, 0.1, 0))).find("keeps the previous"),
        std::string::npos);
}

TEST(SetActivation, ThirtyFrameDragIsOneUndoStep) {
    const PoseLibrary original = editingTestLibrary();
    PoseLibrary lib = original;
    UndoStack stack;
    stack.beginGroup("Change jaw beta0");
    for (int k = 1; k <= 30; ++k)
        ASSERT_TRUE(stack.push(lib, makeSetActivation("а", "jaw", act(0, -0.01 * k, 0))));
    ASSERT_TRUE(stack.endGroup());
    EXPECT_EQ(stack.size(), 1u);
    EXPECT_EQ(stack.undoName(), "Change jaw beta0");
    EXPECT_DOUBLE_EQ(lib.findPose("а")->muscles.at("jaw").beta0, -0.3);
    EXPECT_EQ(lib.findPose("а")->muscles.at("jaw").beta0, -0.01 * 30);
    stack.undo(lib);
    expectSameLibrary(lib, original);
    stack.redo(lib);
    EXPECT_EQ(lib.findPose("а")->muscles.at("jaw").beta0, -0.01 * 30);
}

TEST(SetActivation, DoesNotMergeAcrossTargets) {
    PoseLibrary lib = editingTestLibrary();
    const PoseLibrary original = lib;
    UndoStack stack;
    stack.beginGroup("Two sliders");
    stack.push(lib, makeSetActivation("а", "jaw", act(0, -0.4, 0)));
    stack.push(lib, makeSetActivation("о", "jaw", act(0, -0.2, 0)));
    stack.push(lib, makeSetActivation("а", "jaw", act(0, -0.5, 0)));
    stack.endGroup();
    stack.undo(lib);
    expectSameLibrary(lib, original);
}

TEST(ResetMuscle, AppliesAndReverts) {
    const PoseLibrary lib = editingTestLibrary();
    const PoseLibrary after = checkApplyRevert(lib, makeResetMuscle("о", "corner_L"));
    EXPECT_TRUE(after.findPose("о")->muscles.empty());
    EXPECT_EQ(refusal(lib, makeResetMuscle("о", "jaw")),
              "Muscle \"jaw\" is already at rest in pose \"о\".");
    EXPECT_EQ(refusal(lib, makeResetMuscle("x", "jaw")), "There is no pose \"x\" in the library.");
}

TEST(PastePose, ReplacesAllActivations) {
    const PoseLibrary lib = editingTestLibrary();
    const auto copied = lib.findPose("а")->muscles;
    const PoseLibrary after = checkApplyRevert(lib, makePastePose("о", copied));
    EXPECT_EQ(after.findPose("о")->muscles.size(), 2u);
    EXPECT_EQ(after.findPose("о")->muscles.at("jaw").beta0, -0.3);
    EXPECT_EQ(after.findPose("о")->muscles.count("corner_L"), 1u);
    EXPECT_FALSE(after.findPose("о")->muscles.at("corner_L").sigma);  // replaced, not merged

    EXPECT_EQ(refusal(lib, makePastePose("о", {{"nose", act(0, 0, 0)}})),
              "There is no muscle \"nose\" in the library.");
    EXPECT_NE(refusal(lib, makePastePose("о", {{"corner_R", act(0, 0, 0)}})).find("mirrors"),
              std::string::npos);
    EXPECT_EQ(refusal(lib, makePastePose("о", {{"jaw", act(0, INFINITY, 0)}})),
              "Muscle \"jaw\": beta0 must be a finite number.");
}

TEST(RecordFaceAsPose, SetsAnExistingPoseDroppingTwinsAndRest) {
    const PoseLibrary lib = editingTestLibrary();
    // As PoseField::amplitudes gives them: one per muscle, the twin resolved.
    const std::vector<MuscleActivation> face = {act(0, -0.15, 0), act(0.05, 0, 0), act(-0.05, 0, 0),
                                                act(0, 0, 0)};
    const PoseLibrary after = checkApplyRevert(lib, makeRecordFaceAsPose(lib, "о", face));
    const auto& m = after.findPose("о")->muscles;
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m.at("jaw").beta0, -0.15);
    EXPECT_EQ(m.at("corner_L").alpha0, 0.05);
    EXPECT_FALSE(m.count("corner_R"));               // follows corner_L
    EXPECT_FALSE(m.count("brow"));                   // at rest
    EXPECT_EQ(after.findPose("о")->duration, 0.25);  // only the shape is recorded
}

TEST(RecordFaceAsPose, CreatesAMissingPose) {
    const PoseLibrary lib = editingTestLibrary();
    const PoseLibrary after =
        checkApplyRevert(lib, makeRecordFaceAsPose("б", {{"jaw", act(0, 0.02, 0)}}));
    ASSERT_EQ(after.poses.size(), lib.poses.size() + 1);
    EXPECT_EQ(after.poses.back().key, "б");
    EXPECT_EQ(after.poses.back().muscles.at("jaw").beta0, 0.02);
}

TEST(RecordFaceAsPose, Refusals) {
    const PoseLibrary lib = editingTestLibrary();
    EXPECT_EQ(refusal(lib, makeRecordFaceAsPose("б", {{"nose", act(0, 0, 0)}})),
              "There is no muscle \"nose\" in the library.");
    EXPECT_EQ(refusal(lib, makeRecordFaceAsPose("ё", {})),
              "\"ё\" is an alias of pose \"о\"; remove the alias first.");
    EXPECT_NE(refusal(lib, makeRecordFaceAsPose("ь", {})).find("keeps the previous"),
              std::string::npos);
    EXPECT_THROW(makeRecordFaceAsPose(lib, "о", std::vector<MuscleActivation>(2)),
                 std::invalid_argument);
}

// ---- muscles ----

TEST(AddMuscle, AppliesAndReverts) {
    const PoseLibrary lib = editingTestLibrary();
    Muscle m{"lip", "", 7.5, 3.0, 0.8, {}, ""};
    m.mask.columns = {6, 1};  // wraps around the seam
    const PoseLibrary after = checkApplyRevert(lib, makeAddMuscle(m));
    ASSERT_EQ(after.muscles.size(), 5u);
    EXPECT_EQ(after.muscles.back().name, "lip");
    EXPECT_EQ(after.muscles.back().mask.columns, std::make_pair(6, 1));
}

TEST(AddMuscle, Refusals) {
    const PoseLibrary lib = editingTestLibrary();
    auto add = [&](Muscle m) { return refusal(lib, makeAddMuscle(std::move(m))); };
    EXPECT_EQ(add({"jaw", "", 1, 1, 1, {}, ""}), "A muscle named \"jaw\" already exists.");
    EXPECT_EQ(add({"", "", 1, 1, 1, {}, ""}), "A muscle name must not be empty.");
    EXPECT_EQ(add({" x", "", 1, 1, 1, {}, ""}),
              "A muscle name must not start or end with a space, got \" x\".");
    EXPECT_EQ(add({"x", "", 8, 1, 1, {}, ""}), "The centre column must be in [0, 8), got 8.");
    EXPECT_EQ(add({"x", "", 1, 5.5, 1, {}, ""}), "The centre row must be in [0, 5], got 5.5.");
    EXPECT_EQ(add({"x", "", 1, 1, 0, {}, ""}), "Sigma must be > 0, got 0.");
    Muscle badRows{"x", "", 1, 1, 1, {}, ""};
    badRows.mask.rows = {3, 2};
    EXPECT_EQ(add(badRows), "The mask's first row (3) is above the last (2).");
    Muscle badColumns{"x", "", 1, 1, 1, {}, ""};
    badColumns.mask.columns = {0, 8};
    EXPECT_EQ(add(badColumns), "The mask's last column must be in 0..7, got 8.");
    EXPECT_EQ(add({"x", "", 1, 1, 1, {}, "corner_L"}),
              "Muscle \"corner_L\" already has a mirror twin, \"corner_R\".");
    EXPECT_EQ(add({"x", "", 1, 1, 1, {}, "nose"}), "There is no muscle \"nose\" in the library.");
}

TEST(DeleteMuscle, RemovesItFromEveryPose) {
    const PoseLibrary lib = editingTestLibrary();
    const PoseLibrary after = checkApplyRevert(lib, makeDeleteMuscle("jaw"));
    EXPECT_EQ(after.muscleIndex("jaw"), -1);
    for (const Pose& p : after.poses) EXPECT_FALSE(p.muscles.count("jaw")) << p.key;
    EXPECT_EQ(refusal(lib, makeDeleteMuscle("nose")),
              "There is no muscle \"nose\" in the library.");
}

TEST(DeleteMuscle, BakesItsTwinSoTheTwinsEffectIsUnchanged) {
    const PoseLibrary lib = editingTestLibrary();
    const PoseLibrary after = checkApplyRevert(lib, makeDeleteMuscle("corner_L"));
    const Muscle& twin = after.muscles.at(after.muscleIndex("corner_R"));
    EXPECT_EQ(twin.mirrorOf, "");
    EXPECT_EQ(twin.centerI, 3.0);  // 8 - 5
    EXPECT_EQ(twin.centerJ, 2.0);
    EXPECT_EQ(twin.mask.columns, std::make_pair(1, 3));  // [5, 7] reflected
    EXPECT_EQ(after.findPose("а")->muscles.at("corner_R").alpha0, -0.1);
    EXPECT_EQ(after.findPose("о")->muscles.at("corner_R").sigma, 2.0);

    // Displacements are linear: after = before - (corner_L's own contribution), exactly.
    PoseLibrary onlyLeft = lib;
    onlyLeft.muscles.erase(onlyLeft.muscles.begin() + onlyLeft.muscleIndex("corner_R"));
    for (Pose& p : onlyLeft.poses)
        std::erase_if(p.muscles, [](auto& e) { return e.first != "corner_L"; });
    for (std::size_t k = 0; k < lib.poses.size(); ++k) {
        const auto before = poseDisplacement(lib, lib.poses[k]);
        const auto left = poseDisplacement(onlyLeft, onlyLeft.poses[k]);
        const auto now = poseDisplacement(after, after.poses[k]);
        for (std::size_t n = 0; n < before.size(); ++n) {
            EXPECT_NEAR(now[n].alpha, before[n].alpha - left[n].alpha, 1e-15);
            EXPECT_NEAR(now[n].beta, before[n].beta - left[n].beta, 1e-15);
            EXPECT_NEAR(now[n].r, before[n].r - left[n].r, 1e-15);
        }
    }
}

TEST(RenameMuscle, UpdatesPosesAndMirrorReferences) {
    const PoseLibrary lib = editingTestLibrary();
    const PoseLibrary after = checkApplyRevert(lib, makeRenameMuscle("corner_L", "lip_corner_L"));
    EXPECT_EQ(after.muscles[1].name, "lip_corner_L");
    EXPECT_EQ(after.muscles[2].mirrorOf, "lip_corner_L");
    EXPECT_EQ(after.findPose("а")->muscles.at("lip_corner_L").alpha0, 0.1);
    EXPECT_FALSE(after.findPose("а")->muscles.count("corner_L"));
    EXPECT_EQ(after.findPose("о")->muscles.at("lip_corner_L").sigma, 2.0);

    EXPECT_EQ(refusal(lib, makeRenameMuscle("jaw", "brow")),
              "A muscle named \"brow\" already exists.");
    EXPECT_EQ(refusal(lib, makeRenameMuscle("jaw", "jaw")), "The muscle is already named \"jaw\".");
    EXPECT_EQ(refusal(lib, makeRenameMuscle("nose", "n")),
              "There is no muscle \"nose\" in the library.");
    EXPECT_EQ(refusal(lib, makeRenameMuscle("jaw", "")), "A muscle name must not be empty.");
}

TEST(DuplicateMuscle, CopiesTheMuscleAndItsActivations) {
    const PoseLibrary lib = editingTestLibrary();
    const PoseLibrary after = checkApplyRevert(lib, makeDuplicateMuscle("corner_L", "corner2"));
    ASSERT_EQ(after.muscles.size(), 5u);
    EXPECT_EQ(after.muscles[2].name, "corner2");  // right after the source
    EXPECT_EQ(after.muscles[2].centerI, 5.0);
    EXPECT_EQ(after.muscles[2].mask.columns, std::make_pair(5, 7));
    EXPECT_EQ(after.findPose("а")->muscles.at("corner2").alpha0, 0.1);
    EXPECT_EQ(after.findPose("о")->muscles.at("corner2").sigma, 2.0);

    EXPECT_EQ(refusal(lib, makeDuplicateMuscle("jaw", "brow")),
              "A muscle named \"brow\" already exists.");
    EXPECT_EQ(refusal(lib, makeDuplicateMuscle("corner_R", "c")),
              "Muscle \"corner_R\" is the mirror of \"corner_L\"; duplicate \"corner_L\" instead.");
}

TEST(CreateMirror, AddsALinkedTwin) {
    const PoseLibrary lib = editingTestLibrary();
    const PoseLibrary after = checkApplyRevert(lib, makeCreateMirror("brow", "brow.mirror"));
    ASSERT_EQ(after.muscles.size(), 5u);
    EXPECT_EQ(after.muscles[4].name, "brow.mirror");
    EXPECT_EQ(after.muscles[4].mirrorOf, "brow");
    EXPECT_EQ(resolveMirrors(after)[4].centerI, 4.5);  // 8 - 3.5
    EXPECT_EQ(resolveMirrors(after)[4].sigma, 2.0);
}

TEST(CreateMirror, Refusals) {
    const PoseLibrary lib = editingTestLibrary();
    EXPECT_EQ(refusal(lib, makeCreateMirror("jaw", "jaw.mirror")),
              "Muscle \"jaw\" is centred on column 4, which is its own mirror: its twin would "
              "coincide with it.");
    EXPECT_EQ(refusal(lib, makeCreateMirror("corner_L", "x")),
              "Muscle \"corner_L\" already has a mirror twin, \"corner_R\".");
    EXPECT_EQ(refusal(lib, makeCreateMirror("corner_R", "x")),
              "Muscle \"corner_R\" is itself the mirror of \"corner_L\"; mirror \"corner_L\" "
              "instead.");
    EXPECT_EQ(refusal(lib, makeCreateMirror("brow", "jaw")),
              "A muscle named \"jaw\" already exists.");
}

TEST(SetMirrorOf, UnlinkBakesAndLinkDropsOwnActivations) {
    const PoseLibrary lib = editingTestLibrary();
    PoseLibrary after = checkApplyRevert(lib, makeSetMirrorOf("corner_R", ""));
    EXPECT_EQ(after.muscles[2].mirrorOf, "");
    EXPECT_EQ(after.muscles[2].centerI, 3.0);
    EXPECT_EQ(after.findPose("а")->muscles.at("corner_R").alpha0, -0.1);
    for (std::size_t k = 0; k < lib.poses.size(); ++k) {  // the face is unchanged
        const auto before = poseDisplacement(lib, lib.poses[k]);
        const auto now = poseDisplacement(after, after.poses[k]);
        for (std::size_t n = 0; n < before.size(); ++n) {
            EXPECT_NEAR(now[n].alpha, before[n].alpha, 1e-15);
            EXPECT_NEAR(now[n].r, before[n].r, 1e-15);
        }
    }

    // Link the baked muscle back: its own activations go, the source's are used again.
    PoseLibrary unlinked = after;
    after = checkApplyRevert(unlinked, makeSetMirrorOf("corner_R", "corner_L"));
    EXPECT_EQ(after.muscles[2].mirrorOf, "corner_L");
    EXPECT_FALSE(after.findPose("а")->muscles.count("corner_R"));

    EXPECT_EQ(refusal(lib, makeSetMirrorOf("jaw", "")), "Muscle \"jaw\" is not a mirror twin.");
    EXPECT_EQ(refusal(lib, makeSetMirrorOf("brow", "brow")),
              "A muscle cannot be the mirror of itself.");
    EXPECT_EQ(refusal(lib, makeSetMirrorOf("brow", "corner_L")),
              "Muscle \"corner_L\" already has a mirror twin, \"corner_R\".");
    EXPECT_EQ(refusal(lib, makeSetMirrorOf("corner_L", "brow")),
              "Muscle \"corner_L\" has its own mirror twin, \"corner_R\"; a twin cannot have a "
              "twin.");
    EXPECT_EQ(refusal(lib, makeSetMirrorOf("corner_R", "corner_L")),
              "Muscle \"corner_R\" already mirrors \"corner_L\".");
}

TEST(SetMuscleGeometry, CentreSigmaMaskDescription) {
    const PoseLibrary lib = editingTestLibrary();
    PoseLibrary after = checkApplyRevert(lib, makeSetMuscleCentre("brow", 2.25, 3.5));
    EXPECT_EQ(after.muscles[3].centerI, 2.25);
    EXPECT_EQ(after.muscles[3].centerJ, 3.5);
    after = checkApplyRevert(lib, makeSetMuscleSigma("brow", 0.75));
    EXPECT_EQ(after.muscles[3].sigma, 0.75);
    MuscleMask mask;
    mask.rows = {1, 3};
    after = checkApplyRevert(lib, makeSetMuscleMask("jaw", mask));
    EXPECT_EQ(after.muscles[0].mask.rows, std::make_pair(1, 3));
    EXPECT_FALSE(after.muscles[0].mask.columns);
    after = checkApplyRevert(lib, makeSetMuscleDescription("brow", "raises the brows"));
    EXPECT_EQ(after.muscles[3].description, "raises the brows");

    EXPECT_EQ(refusal(lib, makeSetMuscleCentre("corner_R", 1, 1)),
              "Muscle \"corner_R\" mirrors \"corner_L\", which defines its centre: edit "
              "\"corner_L\" instead.");
    EXPECT_EQ(refusal(lib, makeSetMuscleCentre("brow", -0.5, 1)),
              "The centre column must be in [0, 8), got -0.5.");
    EXPECT_EQ(refusal(lib, makeSetMuscleSigma("brow", -1)), "Sigma must be > 0, got -1.");
    EXPECT_NE(refusal(lib, makeSetMuscleSigma("corner_R", 1)).find("which defines its sigma"),
              std::string::npos);
    mask.rows = {0, 6};
    EXPECT_EQ(refusal(lib, makeSetMuscleMask("jaw", mask)),
              "The mask's last row must be in 0..5, got 6.");
}

TEST(SetMuscleCentre, DragCoalescesToOneCommand) {
    const PoseLibrary original = editingTestLibrary();
    PoseLibrary lib = original;
    UndoStack stack;
    stack.beginGroup("Move brow");
    for (int k = 0; k < 30; ++k) stack.push(lib, makeSetMuscleCentre("brow", 3.5 - 0.1 * k, 4));
    stack.endGroup();
    EXPECT_EQ(lib.muscles[3].centerI, 3.5 - 0.1 * 29);
    stack.undo(lib);
    expectSameLibrary(lib, original);
}

TEST(MuscleNames, MirrorAndUniqueNames) {
    EXPECT_EQ(mirrorMuscleName("corner_L"), "corner_R");
    EXPECT_EQ(mirrorMuscleName("corner_R"), "corner_L");
    EXPECT_EQ(mirrorMuscleName("cheek.l"), "cheek.r");
    EXPECT_EQ(mirrorMuscleName("cheek.R"), "cheek.L");
    EXPECT_EQ(mirrorMuscleName("brow_left"), "brow_right");
    EXPECT_EQ(mirrorMuscleName("browRight"), "browLeft");
    EXPECT_EQ(mirrorMuscleName("jaw"), "jaw.mirror");
    EXPECT_EQ(mirrorMuscleName("_L"), "_L.mirror");  // nothing before the marker
    const PoseLibrary lib = editingTestLibrary();
    EXPECT_EQ(uniqueMuscleName(lib, "lip"), "lip");
    EXPECT_EQ(uniqueMuscleName(lib, "jaw"), "jaw.2");
    PoseLibrary more = lib;
    more.muscles.push_back({"jaw.2", "", 1, 1, 1, {}, ""});
    EXPECT_EQ(uniqueMuscleName(more, "jaw"), "jaw.3");
}

// ---- poses ----

TEST(AddPose, InsertsAtTheIndex) {
    const PoseLibrary lib = editingTestLibrary();
    Pose p;
    p.key = "б";
    p.muscles["jaw"] = act(0, 0.05, 0);
    PoseLibrary after = checkApplyRevert(lib, makeAddPose(p, 1));
    EXPECT_EQ(after.poses[1].key, "б");
    after = checkApplyRevert(lib, makeAddPose(p));
    EXPECT_EQ(after.poses.back().key, "б");
    after = checkApplyRevert(lib, makeAddPose(p, 99));  // clamped to the end
    EXPECT_EQ(after.poses.back().key, "б");

    p.key = "а";
    EXPECT_EQ(refusal(lib, makeAddPose(p)), "A pose \"а\" already exists.");
    p.key = "ё";
    EXPECT_EQ(refusal(lib, makeAddPose(p)),
              "\"ё\" is an alias of pose \"о\"; remove the alias first.");
    p.key = "б";
    p.muscles["corner_R"] = act(0, 0, 0);
    EXPECT_NE(refusal(lib, makeAddPose(p)).find("mirrors"), std::string::npos);
    p.muscles.clear();
    p.duration = 0.0;
    EXPECT_EQ(refusal(lib, makeAddPose(p)), "The duration must be > 0 seconds, got 0.");
}

TEST(DeletePose, RemovesItsAliases) {
    const PoseLibrary lib = editingTestLibrary();
    const PoseLibrary after = checkApplyRevert(lib, makeDeletePose("о"));
    EXPECT_EQ(after.findPose("о"), nullptr);
    EXPECT_FALSE(after.aliases.count("ё"));

    EXPECT_EQ(refusal(lib, makeDeletePose(kRestPoseKey)),
              "The rest pose cannot be deleted: every phrase starts and ends with it.");
    EXPECT_EQ(refusal(lib, makeDeletePose("x")), "There is no pose \"x\" in the library.");
    PoseLibrary fallback = lib;
    fallback.unknown = UnknownPolicy::Fallback;
    fallback.fallbackPose = "а";
    EXPECT_EQ(refusal(fallback, makeDeletePose("а")),
              "Pose \"а\" is the fallback for unknown letters; choose another fallback first.");
}

TEST(RenamePose, UpdatesAliasesAndFallback) {
    PoseLibrary lib = editingTestLibrary();
    lib.unknown = UnknownPolicy::Fallback;
    lib.fallbackPose = "о";
    const PoseLibrary after = checkApplyRevert(lib, makeRenamePose("о", "o"));
    EXPECT_EQ(after.poses[2].key, "o");
    EXPECT_EQ(after.aliases.at("ё"), "o");
    EXPECT_EQ(after.fallbackPose, "o");

    EXPECT_EQ(refusal(lib, makeRenamePose("о", "а")), "A pose \"а\" already exists.");
    EXPECT_EQ(refusal(lib, makeRenamePose("а", "ё")),
              "\"ё\" is an alias of pose \"о\"; remove the alias first.");
    EXPECT_EQ(refusal(lib, makeRenamePose(kRestPoseKey, "neutral")),
              "The rest pose cannot be renamed: every phrase starts and ends with it.");
    EXPECT_EQ(refusal(lib, makeRenamePose("а", "а")), "The pose is already named \"а\".");
}

TEST(PoseProperties, ApplyAndRevert) {
    const PoseLibrary lib = editingTestLibrary();
    EXPECT_EQ(checkApplyRevert(lib, makeSetPoseLabel("а", "open a")).findPose("а")->label,
              "open a");
    EXPECT_EQ(
        checkApplyRevert(lib, makeSetPoseDescription("а", "jaw open")).findPose("а")->description,
        "jaw open");
    EXPECT_EQ(checkApplyRevert(lib, makeSetPoseDuration("а", 0.3)).findPose("а")->duration, 0.3);
    EXPECT_FALSE(
        checkApplyRevert(lib, makeSetPoseDuration("о", std::nullopt)).findPose("о")->duration);
    EXPECT_EQ(checkApplyRevert(lib, makeSetPoseMinHold("а", 0.05)).findPose("а")->minHold, 0.05);
    EXPECT_TRUE(
        checkApplyRevert(lib, makeSetPoseKeepsPrevious("а", true)).findPose("а")->keepsPrevious);
    const auto dom = checkApplyRevert(lib, makeSetPoseDominance("а", Dominance{0.5, 10, 20}))
                         .findPose("а")
                         ->dominance;
    ASSERT_TRUE(dom);
    EXPECT_EQ(dom->strength, 0.5);
    EXPECT_EQ(dom->decay, 20);

    EXPECT_EQ(refusal(lib, makeSetPoseDuration("а", -1)),
              "The duration must be > 0 seconds, got -1.");
    EXPECT_EQ(refusal(lib, makeSetPoseDuration("а", 61)),
              "The duration must be at most 60 seconds, got 61.");
    EXPECT_EQ(refusal(lib, makeSetPoseMinHold("а", -0.1)),
              "The minimum hold must be >= 0 seconds, got -0.1.");
    EXPECT_EQ(refusal(lib, makeSetPoseDominance("а", Dominance{1, 0, 1})),
              "The dominance rise rate must be > 0, got 0.");
    EXPECT_EQ(refusal(lib, makeSetPoseLabel("x", "")), "There is no pose \"x\" in the library.");
}

TEST(PoseProperties, DurationDragCoalesces) {
    const PoseLibrary original = editingTestLibrary();
    PoseLibrary lib = original;
    UndoStack stack;
    stack.beginGroup("Drag duration");
    for (int k = 1; k <= 10; ++k) stack.push(lib, makeSetPoseDuration("а", 0.2 + 0.01 * k));
    stack.push(lib, makeSetPoseLabel("а", "A"));  // a different field: not merged
    stack.endGroup();
    stack.undo(lib);
    expectSameLibrary(lib, original);
}

TEST(Aliases, SetRetargetAndRemove) {
    const PoseLibrary lib = editingTestLibrary();
    EXPECT_EQ(checkApplyRevert(lib, makeSetAlias("А", "а")).aliases.at("А"), "а");
    EXPECT_EQ(checkApplyRevert(lib, makeSetAlias("ё", "а")).aliases.at("ё"), "а");
    EXPECT_FALSE(checkApplyRevert(lib, makeRemoveAlias("ё")).aliases.count("ё"));

    EXPECT_EQ(refusal(lib, makeSetAlias("а", "о")),
              "\"а\" has a pose of its own; delete or rename it first.");
    EXPECT_EQ(refusal(lib, makeSetAlias("й", "и")), "There is no pose \"и\" in the library.");
    EXPECT_EQ(refusal(lib, makeSetAlias("ё", "о")), "\"ё\" already maps to \"о\".");
    EXPECT_EQ(refusal(lib, makeRemoveAlias("й")), "There is no alias for \"й\".");
}

// ---- head ----

TEST(SetControlPoints, AppliesAndReverts) {
    const PoseLibrary lib = editingTestLibrary();
    const std::vector<ControlPointEdit> edits = {{12, {0.1, 0.2, 1.1}}, {13, {0.3, -0.1, 0.9}}};
    const PoseLibrary after = checkApplyRevert(lib, makeSetControlPoints(edits));
    EXPECT_EQ(after.head.rest[12].r, 1.1);
    EXPECT_EQ(after.head.rest[13].alpha, 0.3);
    EXPECT_EQ(makeSetControlPoints(edits)->name(), "Move 2 control points");
}

TEST(SetControlPoints, Refusals) {
    const PoseLibrary lib = editingTestLibrary();
    auto set = [&](std::vector<ControlPointEdit> e) {
        return refusal(lib, makeSetControlPoints(std::move(e)));
    };
    EXPECT_EQ(set({}), "No control point is selected.");
    EXPECT_EQ(set({{48, {0, 0, 1}}}), "Control point 48 is outside the net of 48 points.");
    EXPECT_EQ(set({{-1, {0, 0, 1}}}), "Control point -1 is outside the net of 48 points.");
    EXPECT_EQ(set({{3, {0, 0, 1}}, {3, {0, 0, 1}}}), "Control point 3 is edited twice.");
    EXPECT_EQ(set({{3, {0, 2.0, 1}}}), "Control point 3: beta must be in [-pi/2, pi/2], got 2.");
    EXPECT_EQ(set({{3, {0, 0, 0}}}), "Control point 3: r must be > 0, got 0.");
    EXPECT_EQ(set({{3, {NAN, 0, 1}}}), "Control point 3: alpha must be a finite number.");
}

TEST(SetControlPoints, BoxDragCoalescesOnlyForTheSameSelection) {
    const PoseLibrary original = editingTestLibrary();
    PoseLibrary lib = original;
    UndoStack stack;
    stack.beginGroup("Drag points");
    for (int k = 1; k <= 20; ++k)
        stack.push(lib, makeSetControlPoints(
                            {{13, {0.3, 0, 1.0 + 0.01 * k}}, {12, {0.1, 0, 1.0 + 0.02 * k}}}));
    stack.push(lib, makeSetControlPoints({{12, {0.1, 0, 2.0}}}));  // another selection
    stack.endGroup();
    EXPECT_EQ(lib.head.rest[12].r, 2.0);
    EXPECT_EQ(lib.head.rest[13].r, 1.0 + 0.01 * 20);
    stack.undo(lib);
    expectSameLibrary(lib, original);
}

TEST(SymmetricEditing, PartnersMirrorAlpha) {
    const HeadModel head = editingTestLibrary().head;
    EXPECT_EQ(mirrorControlIndex(head, 5), 3);  // row 0: column 5 <-> 3
    EXPECT_EQ(mirrorControlIndex(head, 8 * 2 + 1), 8 * 2 + 7);
    EXPECT_EQ(mirrorControlIndex(head, 8 * 3 + 4), 8 * 3 + 4);  // the midline
    EXPECT_EQ(mirrorControlIndex(head, 8 * 3), 8 * 3);          // the seam
    EXPECT_THROW(mirrorControlIndex(head, 48), std::out_of_range);

    auto out = withMirroredPartners(head, {{8 + 5, {0.9, 0.1, 1.2}}});
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[1].index, 8 + 3);
    EXPECT_EQ(out[1].value.alpha, -0.9);
    EXPECT_EQ(out[1].value.beta, 0.1);
    EXPECT_EQ(out[1].value.r, 1.2);

    // Both sides selected: the explicit edits are kept as given.
    out = withMirroredPartners(head, {{8 + 5, {0.9, 0, 1}}, {8 + 3, {-0.7, 0, 1}}});
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[1].value.alpha, -0.7);

    // Midline and seam points stay on their columns.
    out = withMirroredPartners(head, {{8 + 4, {0.2, 0.3, 1.1}}, {16, {-3.0, 0.3, 1.1}}});
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].value.alpha, 0.0);
    EXPECT_EQ(out[0].value.r, 1.1);
    EXPECT_EQ(out[1].value.alpha, kTestPi);

    // The symmetric edit keeps a symmetric net symmetric.
    PoseLibrary lib = editingTestLibrary();
    UndoStack stack;
    ASSERT_TRUE(stack.push(lib, makeSetControlPoints(withMirroredPartners(
                                    lib.head, {{8 * 2 + 6, {1.0, -0.2, 1.3}}}))));
    for (int idx = 0; idx < 48; ++idx) {
        const Spherical& p = lib.head.rest[idx];
        const Spherical& q = lib.head.rest[mirrorControlIndex(lib.head, idx)];
        if (idx % 8 == 0) continue;  // the seam: alpha -pi is pi
        EXPECT_NEAR(p.alpha, -q.alpha, 1e-15) << idx;
        EXPECT_EQ(p.beta, q.beta) << idx;
        EXPECT_EQ(p.r, q.r) << idx;
    }
}

// ---- library ----

TEST(LibraryMetadata, AppliesAndReverts) {
    const PoseLibrary lib = editingTestLibrary();
    LibraryMetadata m = metadataOf(lib);
    m.name = "Русский";
    m.author = "A. N. Other";
    m.license = "MIT";
    m.language = "ru-RU";
    m.defaultDuration = 0.15;
    m.unknown = UnknownPolicy::Fallback;
    m.fallbackPose = "а";
    m.pauses.comma = 0.3;
    const PoseLibrary after = checkApplyRevert(lib, makeSetLibraryMetadata(m));
    EXPECT_EQ(after.name, "Русский");
    EXPECT_EQ(after.language, "ru-RU");
    EXPECT_EQ(after.defaultDuration, 0.15);
    EXPECT_EQ(after.unknown, UnknownPolicy::Fallback);
    EXPECT_EQ(after.pauses.comma, 0.3);

    LibraryMetadata bad = metadataOf(lib);
    bad.language = "russian language";
    EXPECT_EQ(refusal(lib, makeSetLibraryMetadata(bad)),
              "The language must be a BCP 47 language tag such as \"ru\" or \"en-GB\" (or "
              "empty), got \"russian language\".");
    bad = metadataOf(lib);
    bad.defaultDuration = 0;
    EXPECT_EQ(refusal(lib, makeSetLibraryMetadata(bad)),
              "The default duration must be > 0 seconds, got 0.");
    bad = metadataOf(lib);
    bad.unknown = UnknownPolicy::Fallback;
    EXPECT_EQ(refusal(lib, makeSetLibraryMetadata(bad)),
              "Choose the fallback pose for unknown letters.");
    bad.fallbackPose = "x";
    EXPECT_EQ(refusal(lib, makeSetLibraryMetadata(bad)),
              "The fallback pose \"x\" is not a pose of the library.");
    bad = metadataOf(lib);
    bad.pauses.word = -1;
    EXPECT_EQ(refusal(lib, makeSetLibraryMetadata(bad)),
              "The word pause must be >= 0 seconds, got -1.");
}

TEST(ReplaceLibrary, AppliesAndReverts) {
    const PoseLibrary lib = editingTestLibrary();
    PoseLibrary other = lib;
    other.poses.erase(other.poses.begin() + 1);
    other.name = "imported";
    const PoseLibrary after = checkApplyRevert(lib, makeReplaceLibrary("Import poses", other));
    expectSameLibrary(after, other);
}

}  // namespace
}  // namespace articula
