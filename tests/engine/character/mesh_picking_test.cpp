// Picking on the character's mesh, (u, v) through the bind, the fit's distances vertex by
// vertex, and the fit's progress and Cancel (the editor's character tools).
#include "articula/character/mesh_picking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "articula/character/character_fit.hpp"
#include "articula/character/fit_distance.hpp"
#include "character_test_heads.hpp"

namespace articula::character {
namespace {

using test::fittedHead;

glm::dvec3 faceForward(const CharacterFile& c) {
    return c.headToMesh.rotation * glm::dvec3(0, 0, 1);
}

double periodicGap(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, 1.0 - d);
}

TEST(MeshPicking, ARayAtTheNoseTipMapsToTheHeadsNoseTip) {
    const auto& head = fittedHead(test::ictHeadPath());
    const CharacterFile& c = head.fitted.file;
    const double h = c.landmarks.headHeight();
    const glm::dvec3 forward = faceForward(c);
    const auto hit = pickMesh(head.fitted.mesh, c.landmarks.noseTip + h * forward, -forward,
                              PickParts::SkinOnly);
    ASSERT_TRUE(hit);
    EXPECT_EQ(head.fitted.mesh.primitives[hit->primitive].role, PartRole::Skin);
    EXPECT_NEAR(hit->distance, h, 0.02 * h);
    EXPECT_LT(glm::length(hit->point - c.landmarks.noseTip), 0.02 * h);
    const auto uv = surfacePointOf(*head.deformer, head.fitted.mesh, *hit);
    ASSERT_TRUE(uv);
    const Landmark* nose = c.library.head.findLandmark(landmark::kNoseTip);
    ASSERT_TRUE(nose);
    // The fitted surface's nose tip is the mesh's: the bind maps one onto the other.
    EXPECT_LT(periodicGap(uv->u, nose->u), 0.03);
    EXPECT_NEAR(uv->v, nose->v, 0.03);
}

TEST(MeshPicking, TheLowerLipMapsBelowTheUpperLip) {
    const auto& head = fittedHead(test::ictHeadPath());
    const CharacterFile& c = head.fitted.file;
    const double h = c.landmarks.headHeight();
    const glm::dvec3 f = faceForward(c);
    auto uvAt = [&](const glm::dvec3& p) {
        const auto hit = pickMesh(head.fitted.mesh, p + h * f, -f, PickParts::SkinOnly);
        EXPECT_TRUE(hit);
        const auto uv = hit ? surfacePointOf(*head.deformer, head.fitted.mesh, *hit)
                            : std::optional<SurfacePoint>{};
        EXPECT_TRUE(uv);
        return uv.value_or(SurfacePoint{});
    };
    const SurfacePoint upper = uvAt(c.landmarks.upperLip), lower = uvAt(c.landmarks.lowerLip);
    const SurfacePoint chin = uvAt(c.landmarks.chin);
    // v runs from the chin's side up to the crown (the lips bind on their own sides).
    EXPECT_GT(upper.v, lower.v);
    EXPECT_GT(lower.v, chin.v);
}

TEST(MeshPicking, MissesAndUnboundPlacesGiveNothing) {
    const auto& head = fittedHead(test::ictHeadPath());
    const CharacterFile& c = head.fitted.file;
    const double h = c.landmarks.headHeight();
    const glm::dvec3 f = faceForward(c);
    // Beside the head, looking past it.
    EXPECT_FALSE(
        pickMesh(head.fitted.mesh, c.landmarks.noseTip + h * f + glm::dvec3(0, 3 * h, 0), -f));
    // A zero direction is no ray.
    EXPECT_FALSE(pickMesh(head.fitted.mesh, c.landmarks.noseTip + h * f, glm::dvec3(0.0)));
    // The back of the head is skin but outside the face: no (u, v) a muscle could use there.
    const glm::dvec3 behind = c.landmarks.noseTip - 2.0 * h * f;
    const auto back = pickMesh(head.fitted.mesh, behind, f, PickParts::SkinOnly);
    ASSERT_TRUE(back);
    EXPECT_FALSE(surfacePointOf(*head.deformer, head.fitted.mesh, *back));
}

TEST(MeshPicking, PosedPositionsAreWhatIsHit) {
    const auto& head = fittedHead(test::ictHeadPath());
    const CharacterFile& c = head.fitted.file;
    const double h = c.landmarks.headHeight();
    const glm::dvec3 f = faceForward(c);
    // The whole mesh moved back by a tenth of the head: the hit is that much further.
    std::vector<std::vector<glm::vec3>> posed;
    for (const auto& p : head.fitted.mesh.primitives) {
        posed.push_back(p.positions);
        for (auto& q : posed.back()) q -= glm::vec3(0.1 * h * f);
    }
    const glm::dvec3 origin = c.landmarks.noseTip + h * f;
    const auto rest = pickMesh(head.fitted.mesh, origin, -f, PickParts::SkinOnly);
    const auto moved = pickMesh(head.fitted.mesh, origin, -f, PickParts::SkinOnly, &posed);
    ASSERT_TRUE(rest && moved);
    EXPECT_NEAR(moved->distance - rest->distance, 0.1 * h, 1e-3 * h);
}

TEST(FitDistances, VertexByVertexTheyAreTheFitsFigures) {
    const auto& head = fittedHead(test::ictHeadPath());
    const CharacterFile& c = head.fitted.file;
    const FitDistances d = fitDistances(c, head.fitted.mesh);
    ASSERT_EQ(d.percent.size(), head.fitted.mesh.primitives.size());
    double sum = 0;
    int n = 0;
    for (std::size_t p = 0; p < d.percent.size(); ++p)
        for (float x : d.percent[p])
            if (x >= 0) {
                EXPECT_EQ(head.fitted.mesh.primitives[p].role, PartRole::Skin);
                sum += x, ++n;
            }
    EXPECT_EQ(n, c.figures.samples);
    EXPECT_NEAR(sum / n, c.figures.meanPercent, 0.01 * c.figures.meanPercent);
    EXPECT_NEAR(d.maxPercent, c.figures.maxPercent, 0.01 * c.figures.maxPercent);
    // The worst region holds the worst vertex.
    EXPECT_LE(glm::length(d.worst - d.worstCentre), d.worstRadius + 1e-9);
    EXPECT_GT(d.worstRadius, 0.0);
}

TEST(FitProgress, StepsComeInOrderAndCancelStopsTheFit) {
    std::vector<double> fractions;
    std::vector<std::string> steps;
    FitOptions o;
    o.progress = [&](double fraction, std::string_view step) {
        fractions.push_back(fraction);
        steps.emplace_back(step);
        return step != "binding";  // cancelled at the last step, after the whole fit
    };
    EXPECT_THROW(fitCharacter(test::ictHeadPath(), test::shippedRussian(), o), FitCancelled);
    ASSERT_GE(steps.size(), 4u);
    EXPECT_EQ(steps.front(), "reading the mesh");
    EXPECT_EQ(steps.back(), "binding");
    // A step may be asked again while it runs (the Assimp read asks every 100 ms whether to
    // go on, at the same fraction); each new step is further on.
    for (std::size_t k = 1; k < fractions.size(); ++k) {
        if (steps[k] == steps[k - 1])
            EXPECT_EQ(fractions[k], fractions[k - 1]) << steps[k];
        else
            EXPECT_GT(fractions[k], fractions[k - 1]) << steps[k];
    }
    // Cancelled at the first step: nothing else is asked.
    int calls = 0;
    o.progress = [&](double, std::string_view) { return ++calls, false; };
    EXPECT_THROW(fitCharacter(test::ictHeadPath(), test::shippedRussian(), o), FitCancelled);
    EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace articula::character
