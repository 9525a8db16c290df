// The fit's figures as the CLI prints them (FitFigures, in the character file) and the editor's
// per-vertex distances (fitDistances: the heat map, the worst region) are one measure: the same
// vertices, the same distance, the same summary, also once the landmarks were moved after the
// fit (the editor's Landmarks step, saved without a refit).
#include "articula/character/fit_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "articula/character/character.hpp"
#include "character_test_heads.hpp"
#include "test_files.hpp"

namespace articula::character {
namespace {

void expectSameFigures(const FitFigures& file, const FitDistances& d) {
    // (The file's head is spherical: its round trip moves the surface by ~1e-15.)
    EXPECT_NEAR(d.figures.meanPercent, file.meanPercent, 1e-9);
    EXPECT_NEAR(d.figures.p95Percent, file.p95Percent, 1e-9);
    EXPECT_NEAR(d.figures.maxPercent, file.maxPercent, 1e-9);
    EXPECT_DOUBLE_EQ(d.figures.headHeight, file.headHeight);
    EXPECT_EQ(d.figures.samples, file.samples);
    // The heat map's vertices are those figures, one by one.
    std::vector<double> all;
    for (const auto& p : d.percent)
        for (float x : p)
            if (x >= 0) all.push_back(x);
    ASSERT_EQ(int(all.size()), file.samples);
    EXPECT_NEAR(*std::max_element(all.begin(), all.end()), file.maxPercent, 1e-4);
    EXPECT_NEAR(d.maxPercent, file.maxPercent, 1e-9);
}

TEST(FitDistance, TheFitsFiguresAreItsHeatMapsOnTheIctHead) {
    const FittedCharacter& f = test::fittedHead(test::ictHeadPath()).fitted;
    expectSameFigures(f.file.figures, fitDistances(f.file, f.mesh));
}

// The nose tip moved back onto the side of the nose, as a drag in the Landmarks step puts it:
// the face region (cut by depth behind the nose tip) takes in more of the head.
FaceLandmarks movedNoseTip(const CharacterFile& c) {
    FaceLandmarks l = c.landmarks;
    const double h = l.headHeight();
    l.noseTip += glm::dvec3(0.04 * h, -0.01 * h, -0.06 * h);
    return l;
}

TEST(FitDistance, MovedLandmarksAreMeasuredAgain) {
    const FittedCharacter& f = test::fittedHead(test::ictHeadPath()).fitted;
    CharacterFile c = f.file;
    c.landmarks = movedNoseTip(c);
    remeasureFit(c, f.mesh);
    // Another set of vertices than the fit measured: the stale figures would disagree.
    EXPECT_NE(c.figures.samples, f.file.figures.samples);
    expectSameFigures(c.figures, fitDistances(c, f.mesh));
    // The surface and its placement are the fit's.
    EXPECT_EQ(c.headToMesh.scale, f.file.headToMesh.scale);
    EXPECT_EQ(c.library.head.rest.size(), f.file.library.head.rest.size());
}

TEST(FitDistance, LandmarksWithoutAHeadHeightAreAnErrorThatChangesNothing) {
    const FittedCharacter& f = test::fittedHead(test::ictHeadPath()).fitted;
    CharacterFile c = f.file;
    FaceLandmarks bad = c.landmarks;
    bad.crown = bad.chin;  // a crown dragged onto the chin
    c.landmarks = bad;
    EXPECT_THROW(remeasureFit(c, f.mesh), CharacterError);
    EXPECT_DOUBLE_EQ(c.figures.maxPercent, f.file.figures.maxPercent);
}

TEST(FitDistance, AChangedRoleIsMeasuredAgain) {
    // The face made "other" in the Parts step: its vertices leave the measure.
    const FittedCharacter& f = test::fittedHead(test::ictHeadPath()).fitted;
    // The file's roles win over the mesh's (the editor's mesh keeps those it was read with).
    CharacterFile c = f.file;
    int changed = 0;
    for (auto& part : c.parts)
        if (part.name == "M_Face" || part.material == "M_Face")
            part.role = PartRole::Other, ++changed;
    ASSERT_EQ(changed, 1);
    remeasureFit(c, f.mesh);
    EXPECT_LT(c.figures.samples, f.file.figures.samples);
    expectSameFigures(c.figures, fitDistances(c, f.mesh));
}

class FitDistanceFileTest : public test::ScratchDirTest {};

TEST_F(FitDistanceFileTest, TheSameFiguresOnceSavedAndOpenedAsTheEditorOpensIt) {
    const FittedCharacter& f = test::fittedHead(test::ictHeadPath()).fitted;
    CharacterFile c = f.file;
    c.meshPath = test::ictHeadPath();
    c.landmarks = movedNoseTip(c);
    remeasureFit(c, f.mesh);
    const std::string path = dir_ + "/head.character.json";
    saveCharacterFile(c, path);
    const CharacterFile back = readCharacterFile(path);
    const CharacterMesh mesh = loadCharacterMesh(back, path);
    const FitDistances d = fitDistances(back, mesh);
    EXPECT_NEAR(d.figures.maxPercent, back.figures.maxPercent, 1e-6);
    EXPECT_NEAR(d.figures.meanPercent, back.figures.meanPercent, 1e-6);
    EXPECT_EQ(d.figures.samples, back.figures.samples);
}

}  // namespace
}  // namespace articula::character
