// The fit on the two real heads: landmarks where a face has them, the figures within the
// issue's goal, the roles, and the bind's promises (exact zeros at rest, nothing outside the
// face, the static parts still).
#include "articula/character/character_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "articula/character/deformer.hpp"
#include "articula/character/mesh_reader.hpp"
#include "articula/character/parts.hpp"
#include "character_test_heads.hpp"

namespace articula::character {
namespace {

using test::fittedHead;

void expectPlausibleFace(const FaceLandmarks& l) {
    const double h = l.headHeight();
    ASSERT_GT(h, 0);
    // The head's own left is +x; corners and eyes mirror about the nose's midline.
    const double mid = l.noseTip.x;
    EXPECT_GT(l.mouthCornerLeft.x, mid);
    EXPECT_LT(l.mouthCornerRight.x, mid);
    EXPECT_NEAR(l.mouthCornerLeft.x - mid, mid - l.mouthCornerRight.x, 0.02 * h);
    EXPECT_NEAR(l.eyeOuterLeft.x - mid, mid - l.eyeOuterRight.x, 0.02 * h);
    EXPECT_GT(l.eyeOuterLeft.x, l.eyeInnerLeft.x);
    EXPECT_LT(l.eyeOuterRight.x, l.eyeInnerRight.x);
    // Top to bottom: eyes, nose tip, upper lip, the corners' line, lower lip, chin.
    EXPECT_GT(l.eyeInnerLeft.y, l.noseTip.y);
    EXPECT_GT(l.noseTip.y, l.upperLip.y);
    EXPECT_GT(l.upperLip.y, l.lowerLip.y);
    EXPECT_GT(l.lowerLip.y, l.chin.y);
    // The nose is the most forward of them; a mouth is a third to a half of the eyes' span.
    EXPECT_GT(l.noseTip.z, l.upperLip.z);
    const double mouth = glm::length(l.mouthCornerLeft - l.mouthCornerRight);
    const double eyes = glm::length(l.eyeOuterLeft - l.eyeOuterRight);
    EXPECT_GT(mouth, 0.35 * eyes);
    EXPECT_LT(mouth, 0.9 * eyes);
    ASSERT_EQ(l.seamUpper.size(), l.seamLower.size());
    ASSERT_GE(l.seamUpper.size(), 3u);
    for (std::size_t k = 0; k < l.seamUpper.size(); ++k)
        EXPECT_GE(l.seamUpper[k].y, l.seamLower[k].y - 1e-9);
}

TEST(CharacterFit, IctHeadLandmarksAndFiguresMeetTheGoal) {
    const auto& c = fittedHead(test::ictHeadPath()).fitted.file;
    expectPlausibleFace(c.landmarks);
    // ICT FaceKit is in centimetres, about 20 cm from chin to crown.
    EXPECT_NEAR(c.figures.headHeight, 20.6, 1.5);
    EXPECT_LE(c.figures.meanPercent, 0.5);
    EXPECT_LE(c.figures.p95Percent, 1.5);
    EXPECT_GT(c.figures.samples, 3000);
}

TEST(CharacterFit, ValidAvatarLandmarksAndFiguresMeetTheGoal) {
    const auto& c = fittedHead(test::validHeadPath()).fitted.file;
    expectPlausibleFace(c.landmarks);
    EXPECT_NEAR(c.figures.headHeight, 0.22, 0.03);  // metres
    EXPECT_LE(c.figures.meanPercent, 0.5);
    EXPECT_LE(c.figures.p95Percent, 1.5);
}

TEST(CharacterFit, PartsOfTheTwoHeads) {
    auto roleOf = [](const CharacterFile& c, const std::string& name) {
        for (const auto& p : c.parts)
            if (p.name == name || p.material == name) return p.role;
        ADD_FAILURE() << "no part " << name;
        return PartRole::Other;
    };
    const auto& ict = fittedHead(test::ictHeadPath()).fitted.file;
    EXPECT_EQ(roleOf(ict, "M_Face"), PartRole::Skin);
    EXPECT_EQ(roleOf(ict, "M_BackHead"), PartRole::Skin);
    EXPECT_EQ(roleOf(ict, "M_Teeth"), PartRole::LowerTeeth);  // both rows: only the lower moves
    EXPECT_EQ(roleOf(ict, "M_GumsTongue"), PartRole::LowerTeeth);
    EXPECT_EQ(roleOf(ict, "M_ScleraLeft"), PartRole::Eyes);
    EXPECT_EQ(roleOf(ict, "M_EyeLashes"), PartRole::Other);
    const auto& valid = fittedHead(test::validHeadPath()).fitted.file;
    EXPECT_EQ(roleOf(valid, "H_DDS_HighRes"), PartRole::Skin);  // by size: no name says skin
    EXPECT_EQ(roleOf(valid, "h_TeethDown"), PartRole::LowerTeeth);
    EXPECT_EQ(roleOf(valid, "h_TeethUp"), PartRole::UpperTeeth);
    EXPECT_EQ(roleOf(valid, "h_L_eye"), PartRole::Eyes);
    EXPECT_EQ(roleOf(valid, "h_L_gland"), PartRole::Other);
}

TEST(CharacterFit, PartOverrideWinsAndAnUnknownNameIsAnError) {
    FitOptions o;
    o.parts = {parsePartOverride("M_EyeLashes=eyes")};
    CharacterMesh mesh = readCharacterMeshFile(test::ictHeadPath());
    classifyByName(mesh, o.parts);
    for (const auto& p : mesh.primitives)
        if (p.material == "M_EyeLashes") {
            EXPECT_EQ(p.role, PartRole::Eyes);
        }
    EXPECT_THROW(classifyByName(mesh, {parsePartOverride("NoSuchPart=skin")}), CharacterError);
    EXPECT_THROW(parsePartOverride("M_Face"), CharacterError);
    EXPECT_THROW(parsePartOverride("M_Face=hair"), CharacterError);
}

// At rest (no weights, or the rest pose) every delta is exactly 0.0; a pose moves the face,
// never the eyes or upper teeth, and nothing outside the face.
void expectBindPromises(const test::FittedHead& head) {
    const Deformer& d = *head.deformer;
    const CharacterMesh& mesh = head.fitted.mesh;
    const MorphTargets rest = d.targets(std::vector<TargetSpec>{
        {"none", {}, {}, TargetSide::Both}, {"rest", {{"rest", 1.0}}, {}, TargetSide::Both}});
    for (const auto& p : rest.primitives)
        for (const auto& t : p.deltas)
            for (const auto& v : t) {
                ASSERT_EQ(v.x, 0.0f);
                ASSERT_EQ(v.y, 0.0f);
                ASSERT_EQ(v.z, 0.0f);
            }
    const MorphTargets a =
        d.targets(std::vector<TargetSpec>{{"a", {{"а", 1.0}}, {}, TargetSide::Both}});
    const FaceLandmarks& l = head.fitted.file.landmarks;
    const double h = l.headHeight();
    double largest = 0;
    for (std::size_t k = 0; k < a.primitives.size(); ++k) {
        const CharacterPrimitive& p = mesh.primitives[d.movingPrimitives()[k]];
        EXPECT_TRUE(p.role == PartRole::Skin || p.role == PartRole::LowerTeeth) << p.name;
        ASSERT_EQ(a.primitives[k].deltas[0].size(), p.positions.size());
        for (std::size_t v = 0; v < p.positions.size(); ++v) {
            const glm::vec3 delta = a.primitives[k].deltas[0][v];
            largest = std::max(largest, double(glm::length(delta)));
            // The skin's back of the head, crown, neck and below: exactly still (the tongue,
            // deep in the mouth, rides on the jaw).
            const glm::dvec3 q(p.positions[v]);
            if (p.role == PartRole::Skin &&
                (q.z < l.noseTip.z - 0.45 * h || q.y > l.eyeInnerLeft.y + 0.4 * h ||
                 q.y < l.chin.y - 0.25 * h)) {
                ASSERT_EQ(delta, glm::vec3(0.0f))
                    << p.name << " vertex " << v << " at " << q.x << " " << q.y << " " << q.z;
            }
        }
    }
    EXPECT_GT(largest, 0.02 * h);  // the jaw opens
}

TEST(CharacterBind, IctRestIsExactlyZeroAndNothingOutsideTheFaceMoves) {
    expectBindPromises(fittedHead(test::ictHeadPath()));
}
TEST(CharacterBind, ValidRestIsExactlyZeroAndNothingOutsideTheFaceMoves) {
    expectBindPromises(fittedHead(test::validHeadPath()));
}

}  // namespace
}  // namespace articula::character

namespace articula::character {
namespace {

// A one-sided target (the ARKit _L/_R shapes) moves that side of the face only.
TEST(CharacterBind, ALeftTargetMovesTheCharactersLeftOnly) {
    const auto& head = test::fittedHead(test::validHeadPath());
    const FaceLandmarks& l = head.fitted.file.landmarks;
    const double mid = 0.5 * (l.mouthCornerLeft.x + l.mouthCornerRight.x);
    const double ramp = 0.25 * glm::length(l.mouthCornerLeft - l.mouthCornerRight);
    TargetSpec spec{"u_left", {{"у", 1.0}}, {}, TargetSide::Left};
    const MorphTargets t = head.deformer->targets(std::vector<TargetSpec>{spec});
    double left = 0;
    for (std::size_t k = 0; k < t.primitives.size(); ++k) {
        const auto& p =
            head.fitted.mesh.primitives[std::size_t(head.deformer->movingPrimitives()[k])];
        for (std::size_t v = 0; v < p.positions.size(); ++v) {
            const glm::vec3 d = t.primitives[k].deltas[0][v];
            if (p.positions[v].x < mid - 1.01 * ramp) {
                ASSERT_EQ(d, glm::vec3(0.0f)) << p.name << " vertex " << v;
            }
            if (p.positions[v].x > mid + ramp) left = std::max(left, double(glm::length(d)));
        }
    }
    EXPECT_GT(left, 0.001);  // the left corner moves (metres)
}

}  // namespace
}  // namespace articula::character
