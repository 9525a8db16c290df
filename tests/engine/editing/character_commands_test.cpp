// The character setup's edits are Commands on the document's one undo stack: a role change is
// one step, a landmark drag (many moves and the seam traced at release) is one step, Re-detect
// is one step, and each undoes exactly, in order with the library's own edits.
#include "articula/editing/character_commands.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "articula/editing/document.hpp"
#include "articula/editing/library_commands.hpp"

namespace articula {
namespace {

using character::FaceLandmarks;
using character::PartRole;

FaceLandmarks someFace() {
    FaceLandmarks l;
    l.eyeOuterLeft = {3, 5, 0}, l.eyeInnerLeft = {1, 5, 0};
    l.eyeInnerRight = {-1, 5, 0}, l.eyeOuterRight = {-3, 5, 0};
    l.mouthCornerLeft = {2, 0, 0}, l.mouthCornerRight = {-2, 0, 0};
    l.upperLip = {0, 0.5, 1}, l.lowerLip = {0, -0.5, 1};
    l.noseTip = {0, 2.5, 2}, l.chin = {0, -3, 0.5}, l.crown = {0, 12, -2};
    l.seamUpper = {{-2, 0, 0}, {0, 0.1, 1}, {2, 0, 0}};
    l.seamLower = {{-2, 0, 0}, {0, -0.1, 1}, {2, 0, 0}};
    return l;
}

bool same(const FaceLandmarks& a, const FaceLandmarks& b) {
    const auto na = character::namedLandmarks(a), nb = character::namedLandmarks(b);
    for (std::size_t k = 0; k < na.size(); ++k)
        if (na[k].second != nb[k].second) return false;
    return a.seamUpper == b.seamUpper && a.seamLower == b.seamLower;
}

struct CharacterCommands : ::testing::Test {
    Document doc;
    CharacterSetup setup{{"M_Face", "M_Eyes"}, {PartRole::Skin, PartRole::Other}, someFace(), 0};
};

TEST_F(CharacterCommands, ARoleChangeIsOneUndoableStep) {
    ASSERT_TRUE(doc.push(makeSetPartRole(setup, 1, PartRole::Eyes)));
    EXPECT_EQ(setup.roles[1], PartRole::Eyes);
    EXPECT_EQ(doc.undoName(), "Set role of M_Eyes to eyes");
    EXPECT_TRUE(doc.isDirty());
    const auto revision = setup.revision;
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(setup.roles[1], PartRole::Other);
    EXPECT_NE(setup.revision, revision);
    ASSERT_TRUE(doc.redo());
    EXPECT_EQ(setup.roles[1], PartRole::Eyes);
}

TEST_F(CharacterCommands, RoleRefusalsSayWhy) {
    std::string why;
    EXPECT_FALSE(doc.push(makeSetPartRole(setup, 2, PartRole::Eyes), &why));
    EXPECT_EQ(why, "There is no part 2 (the mesh has 2).");
    EXPECT_FALSE(doc.push(makeSetPartRole(setup, 0, PartRole::Skin), &why));
    EXPECT_EQ(why, "The part is skin already.");
    EXPECT_FALSE(doc.canUndo());
}

TEST_F(CharacterCommands, ADragWithItsSeamIsOneStepAndUndoesExactly) {
    const FaceLandmarks before = setup.landmarks;
    doc.beginGroup("Move landmark chin");
    for (int k = 1; k <= 50; ++k)
        ASSERT_TRUE(doc.push(makeMoveLandmark(setup, "chin", {0, -3 - 0.01 * k, 0.5})));
    ASSERT_TRUE(doc.push(makeSetSeam(setup, {{-2, 0, 0}, {0, 0.2, 1}, {2, 0, 0}},
                                     {{-2, 0, 0}, {0, -0.2, 1}, {2, 0, 0}})));
    ASSERT_TRUE(doc.endGroup());
    EXPECT_EQ(doc.history().size(), 1u);
    EXPECT_EQ(doc.history().position(), 1u);
    const FaceLandmarks after = setup.landmarks;
    EXPECT_DOUBLE_EQ(after.chin.y, -3.5);
    EXPECT_DOUBLE_EQ(after.seamUpper[1].y, 0.2);
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(same(setup.landmarks, before));
    ASSERT_TRUE(doc.redo());
    EXPECT_TRUE(same(setup.landmarks, after));
}

TEST_F(CharacterCommands, LandmarkRefusalsSayWhy) {
    std::string why;
    EXPECT_FALSE(doc.push(makeMoveLandmark(setup, "ear", {0, 0, 0}), &why));
    EXPECT_EQ(why, "There is no landmark \"ear\".");
    EXPECT_FALSE(doc.push(makeMoveLandmark(setup, "chin", {0, std::nan(""), 0}), &why));
    EXPECT_EQ(why, "Landmark \"chin\" must be a finite point.");
    EXPECT_FALSE(doc.push(makeMoveLandmark(setup, "mouth_corner_left", {-3, 0, 0}), &why));
    EXPECT_NE(why.find("left mouth corner"), std::string::npos);
    EXPECT_FALSE(doc.push(makeMoveLandmark(setup, "crown", {0, -4, 0}), &why));
    EXPECT_EQ(why, "The crown must lie above the chin.");
    EXPECT_FALSE(doc.push(makeSetSeam(setup, {{0, 0, 0}}, {{0, 0, 0}}), &why));
    EXPECT_FALSE(doc.canUndo());
}

TEST_F(CharacterCommands, RedetectAndLibraryEditsShareOneHistory) {
    ASSERT_TRUE(doc.push(makeMoveLandmark(setup, "nose_tip", {0, 2, 3})));
    const std::string oldAuthor = doc.library().author;
    LibraryMetadata metadata = metadataOf(doc.library());
    metadata.author = "someone else";
    ASSERT_TRUE(doc.push(makeSetLibraryMetadata(metadata)));
    ASSERT_TRUE(doc.push(makeRedetectLandmarks(setup, someFace())));
    EXPECT_TRUE(same(setup.landmarks, someFace()));
    EXPECT_EQ(doc.undoName(), "Re-detect landmarks");
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(setup.landmarks.noseTip, glm::dvec3(0, 2, 3));
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.library().author, oldAuthor);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(setup.landmarks.noseTip, someFace().noseTip);
}

}  // namespace
}  // namespace articula
