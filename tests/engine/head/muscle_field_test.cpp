// Muscle displacements against MODEL.md §3's formula, written out here independently.
#include "articula/head/muscle_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "library_test_support.hpp"

namespace articula {
namespace {

using test::kPi;

// A library with one bare muscle per entry of `muscles` on the 12 x 8 sphere head.
PoseLibrary withMuscles(std::vector<Muscle> muscles) {
    PoseLibrary lib;
    lib.head = test::makeSphereHead(12, 8);
    lib.muscles = std::move(muscles);
    Pose rest;
    rest.key = kRestPoseKey;
    lib.poses = {rest};
    return lib;
}

Muscle muscle(const std::string& name, double ci, double cj, double sigma) {
    Muscle m;
    m.name = name;
    m.centerI = ci;
    m.centerJ = cj;
    m.sigma = sigma;
    return m;
}

Pose pose(std::map<std::string, MuscleActivation> muscles) {
    Pose p;
    p.key = std::string(1, 'p');  // not = "p": GCC 12 warns falsely (-Wrestrict)
    p.muscles = std::move(muscles);
    return p;
}

// F(i, ic) * F(j, jc) with the closed-direction distance taken by hand.
double bell(int i, int j, double ci, double cj, double sigma, int nu) {
    double di = std::fabs(i - ci);
    if (nu - di < di) di = nu - di;
    const double dj = j - cj;
    const double f = 1.0 / std::sqrt(2.0 * kPi);
    return f * std::exp(-di * di / (2 * sigma * sigma)) * f *
           std::exp(-dj * dj / (2 * sigma * sigma));
}

TEST(MuscleField, GaussianKeepsTheOneOverRootTwoPiFactor) {
    EXPECT_DOUBLE_EQ(gaussian(0.0, 1.0), 0.3989422804014327);
    EXPECT_DOUBLE_EQ(gaussian(2.0, 2.0), 0.3989422804014327 * std::exp(-0.5));
    EXPECT_DOUBLE_EQ(gaussian(-3.0, 1.5), gaussian(3.0, 1.5));
    EXPECT_DOUBLE_EQ(peakDisplacement(2.0 * kPi), 1.0);
    EXPECT_DOUBLE_EQ(peakDisplacement(0.5), 0.5 / (2.0 * kPi));
}

TEST(MuscleField, WrappedDistanceTakesTheShortWayRound) {
    EXPECT_DOUBLE_EQ(wrappedDistance(11, 0.5, 12), 1.5);
    EXPECT_DOUBLE_EQ(wrappedDistance(0.5, 11, 12), 1.5);
    EXPECT_NEAR(wrappedDistance(0, 11.9, 12), 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(wrappedDistance(3, 9, 12), 6.0);  // opposite: both ways equal
    EXPECT_DOUBLE_EQ(wrappedDistance(4, 6.5, 12), 2.5);
}

TEST(MuscleField, PeakOfAnIntegerCentredMuscleIsAmplitudeOverTwoPi) {
    const PoseLibrary lib = withMuscles({muscle("m", 6, 4, 1.0)});
    const auto d = poseDisplacement(lib, pose({{"m", {0.3, -0.6, 0.9, std::nullopt}}}));
    const int nu = 12;
    EXPECT_DOUBLE_EQ(d[6 + nu * 4].alpha, 0.3 / (2 * kPi));
    EXPECT_DOUBLE_EQ(d[6 + nu * 4].beta, -0.6 / (2 * kPi));
    EXPECT_DOUBLE_EQ(d[6 + nu * 4].r, 0.9 / (2 * kPi));
    // One step away along i: one factor exp(-1/2); diagonal: exp(-1).
    EXPECT_DOUBLE_EQ(d[7 + nu * 4].r, 0.9 / (2 * kPi) * std::exp(-0.5));
    EXPECT_DOUBLE_EQ(d[5 + nu * 5].r, 0.9 / (2 * kPi) * std::exp(-1.0));
}

TEST(MuscleField, SingleFractionalMuscleMatchesTheFormulaEverywhere) {
    const double ci = 5.3, cj = 3.7, s = 1.2;
    const PoseLibrary lib = withMuscles({muscle("m", ci, cj, s)});
    const auto d = poseDisplacement(lib, pose({{"m", {0.2, -0.4, 0.1, std::nullopt}}}));
    ASSERT_EQ(d.size(), 96u);
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 12; ++i) {
            const double b = bell(i, j, ci, cj, s, 12);
            EXPECT_NEAR(d[i + 12 * j].alpha, 0.2 * b, 1e-15) << i << "," << j;
            EXPECT_NEAR(d[i + 12 * j].beta, -0.4 * b, 1e-15) << i << "," << j;
            EXPECT_NEAR(d[i + 12 * j].r, 0.1 * b, 1e-15) << i << "," << j;
        }
}

TEST(MuscleField, OverlappingMusclesAdd) {
    const PoseLibrary lib = withMuscles({muscle("a", 4, 3, 1.0), muscle("b", 5.5, 4, 2.0)});
    const auto d = poseDisplacement(
        lib, pose({{"a", {0.1, 0.0, 0.3, std::nullopt}}, {"b", {-0.2, 0.5, 0.4, std::nullopt}}}));
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 12; ++i) {
            const double ba = bell(i, j, 4, 3, 1.0, 12), bb = bell(i, j, 5.5, 4, 2.0, 12);
            EXPECT_NEAR(d[i + 12 * j].alpha, 0.1 * ba - 0.2 * bb, 1e-15);
            EXPECT_NEAR(d[i + 12 * j].beta, 0.5 * bb, 1e-15);
            EXPECT_NEAR(d[i + 12 * j].r, 0.3 * ba + 0.4 * bb, 1e-15);
        }
    // The overlap is real: at (5, 3) both contribute noticeably.
    EXPECT_GT(bell(5, 3, 4, 3, 1.0, 12), 0.05);
    EXPECT_GT(bell(5, 3, 5.5, 4, 2.0, 12), 0.05);
}

TEST(MuscleField, DistanceWrapsAtTheSeam) {
    const PoseLibrary lib = withMuscles({muscle("back", 0.5, 4, 1.0)});
    const auto d = poseDisplacement(lib, pose({{"back", {0.0, 0.0, 1.0, std::nullopt}}}));
    const double f2 = 1.0 / (2 * kPi);
    // Column 11 is 1.5 steps from 0.5 across the seam (not 10.5).
    EXPECT_DOUBLE_EQ(d[11 + 12 * 4].r, f2 * std::exp(-1.5 * 1.5 / 2));
    EXPECT_DOUBLE_EQ(d[11 + 12 * 4].r, d[2 + 12 * 4].r);  // 2 is also 1.5 away
    EXPECT_DOUBLE_EQ(d[0 + 12 * 4].r, d[1 + 12 * 4].r);
    EXPECT_GT(d[11 + 12 * 4].r, 0.3 * f2);
}

TEST(MuscleField, RowsMaskCutsTheBellOff) {
    Muscle m = muscle("jaw", 6, 3, 1.5);
    m.mask.rows = std::make_pair(1, 3);
    const PoseLibrary lib = withMuscles({m});
    const auto d = poseDisplacement(lib, pose({{"jaw", {0.0, -0.5, 0.0, std::nullopt}}}));
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 12; ++i) {
            const double expected = (j >= 1 && j <= 3) ? -0.5 * bell(i, j, 6, 3, 1.5, 12) : 0.0;
            EXPECT_DOUBLE_EQ(d[i + 12 * j].beta, expected) << i << "," << j;
        }
    EXPECT_NE(bell(6, 4, 6, 3, 1.5, 12), 0.0);  // row 4 would move without the mask
}

TEST(MuscleField, ColumnsMaskMayWrapAroundTheSeam) {
    Muscle m = muscle("back", 0, 4, 2.0);
    m.mask.columns = std::make_pair(10, 1);  // 10, 11, 0, 1
    const PoseLibrary lib = withMuscles({m});
    const auto d = poseDisplacement(lib, pose({{"back", {0.0, 0.0, 1.0, std::nullopt}}}));
    for (int i = 0; i < 12; ++i) {
        const bool inside = i >= 10 || i <= 1;
        const double expected = inside ? bell(i, 4, 0, 4, 2.0, 12) : 0.0;
        EXPECT_DOUBLE_EQ(d[i + 12 * 4].r, expected) << i;
    }
}

TEST(MuscleField, ResolveMirrorsReflectsCentreAndColumnsMask) {
    PoseLibrary lib = test::makeTestLibrary();  // corner_left (8, 3.5), columns [6, 9]
    const auto resolved = resolveMirrors(lib);
    const Muscle& right = resolved[2];
    EXPECT_EQ(right.name, "corner_right");
    EXPECT_EQ(right.mirrorOf, "corner_left");
    EXPECT_DOUBLE_EQ(right.centerI, 4.0);
    EXPECT_DOUBLE_EQ(right.centerJ, 3.5);
    EXPECT_DOUBLE_EQ(right.sigma, 1.0);
    EXPECT_EQ(right.mask.columns, std::make_pair(3, 6));
    EXPECT_FALSE(right.mask.rows.has_value());
    // Column 0 (the seam) and fractional centres reflect into [0, nu).
    lib.muscles[1].centerI = 0.0;
    EXPECT_DOUBLE_EQ(resolveMirrors(lib)[2].centerI, 0.0);
    lib.muscles[1].centerI = 11.25;
    EXPECT_DOUBLE_EQ(resolveMirrors(lib)[2].centerI, 0.75);
}

TEST(MuscleField, MirrorIsTheTwinReflectedWithAlphaNegated) {
    Muscle left = muscle("left", 8.5, 3, 1.3);
    Muscle right;
    right.name = "right";
    right.mirrorOf = "left";
    const PoseLibrary lib = withMuscles({left, right});
    const auto d = poseDisplacement(lib, pose({{"left", {0.4, 0.2, 0.1, std::nullopt}}}));
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 12; ++i) {
            const double bl = bell(i, j, 8.5, 3, 1.3, 12), br = bell(i, j, 3.5, 3, 1.3, 12);
            EXPECT_NEAR(d[i + 12 * j].alpha, 0.4 * bl - 0.4 * br, 1e-15);
            EXPECT_NEAR(d[i + 12 * j].beta, 0.2 * (bl + br), 1e-15);
            EXPECT_NEAR(d[i + 12 * j].r, 0.1 * (bl + br), 1e-15);
            // The face stays symmetric: alpha antisymmetric about the midline, the rest even.
            const int m = (12 - i) % 12;
            EXPECT_NEAR(d[i + 12 * j].alpha, -d[m + 12 * j].alpha, 1e-15);
            EXPECT_NEAR(d[i + 12 * j].beta, d[m + 12 * j].beta, 1e-15);
        }
}

TEST(MuscleField, PerPoseSigmaOverridesTheMuscleWidth) {
    const PoseLibrary lib = withMuscles({muscle("m", 6, 4, 1.0)});
    const auto d = poseDisplacement(lib, pose({{"m", {0.0, 0.0, 1.0, 2.5}}}));
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 12; ++i) EXPECT_NEAR(d[i + 12 * j].r, bell(i, j, 6, 4, 2.5, 12), 1e-15);
}

TEST(MuscleField, KeepsPreviousPoseAndRestDoNotMove) {
    const PoseLibrary lib = test::makeTestLibrary();
    for (const char* key : {"ь", "rest"}) {
        const auto d = poseDisplacement(lib, *lib.findPose(key));
        for (const Spherical& s : d) {
            EXPECT_EQ(s.alpha, 0.0);
            EXPECT_EQ(s.beta, 0.0);
            EXPECT_EQ(s.r, 0.0);
        }
    }
}

TEST(MuscleField, BadInputThrowsInsteadOfProducingNaN) {
    PoseLibrary lib = withMuscles({muscle("m", 6, 4, 0.0)});
    EXPECT_THROW(poseDisplacement(lib, pose({{"m", {0, 0, 1, std::nullopt}}})),
                 std::invalid_argument);
    lib.muscles[0].sigma = 1.0;
    lib.head.rest.pop_back();
    EXPECT_THROW(poseDisplacement(lib, pose({})), std::invalid_argument);
}

TEST(MuscleField, DeformedNetIsRestPlusDisplacementInCartesian) {
    const PoseLibrary lib = test::makeTestLibrary();
    const Pose& a = *lib.findPose("а");
    const auto d = poseDisplacement(lib, a);
    const auto net = deformedNet(lib, a);
    for (std::size_t k = 0; k < net.size(); ++k) {
        const Spherical& r = lib.head.rest[k];
        const double al = r.alpha + d[k].alpha, be = r.beta + d[k].beta, rr = r.r + d[k].r;
        EXPECT_DOUBLE_EQ(net[k].x, rr * std::cos(be) * std::sin(al));
        EXPECT_DOUBLE_EQ(net[k].y, rr * std::sin(be));
        EXPECT_DOUBLE_EQ(net[k].z, rr * std::cos(be) * std::cos(al));
    }
}

TEST(PoseField, MixIsRestPlusWeightedSumOfDisplacements) {
    const PoseLibrary lib = test::makeTestLibrary();
    const PoseField field(lib);
    const auto da = poseDisplacement(lib, lib.poses[1]);
    const auto dov = poseDisplacement(lib, lib.poses[2]);
    const PoseWeight mix[] = {{1, 0.25}, {2, 0.75}};
    std::vector<Spherical> s;
    field.sphericalNet(mix, s);
    std::vector<glm::dvec3> xyz;
    field.net(mix, xyz);
    ASSERT_EQ(s.size(), lib.head.rest.size());
    ASSERT_EQ(xyz.size(), lib.head.rest.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
        const Spherical& r = lib.head.rest[k];
        const Spherical want{r.alpha + 0.25 * da[k].alpha + 0.75 * dov[k].alpha,
                             r.beta + 0.25 * da[k].beta + 0.75 * dov[k].beta,
                             r.r + 0.25 * da[k].r + 0.75 * dov[k].r};
        EXPECT_DOUBLE_EQ(s[k].alpha, want.alpha);
        EXPECT_DOUBLE_EQ(s[k].beta, want.beta);
        EXPECT_DOUBLE_EQ(s[k].r, want.r);
        const glm::dvec3 c = toCartesian(want);
        EXPECT_NEAR(xyz[k].x, c.x, 1e-15);
        EXPECT_NEAR(xyz[k].y, c.y, 1e-15);
        EXPECT_NEAR(xyz[k].z, c.z, 1e-15);
    }
    // The pose's own displacement is moving something, so the test can fail.
    EXPECT_GT(std::fabs(da[6 + 12 * 2].beta), 0.05);
    // An empty mix is the rest net; a single full weight is the pose.
    field.sphericalNet({}, s);
    for (std::size_t k = 0; k < s.size(); ++k) EXPECT_EQ(s[k].r, lib.head.rest[k].r);
    const PoseWeight one[] = {{1, 1.0}};
    const auto single = field.net(one);
    const auto direct = deformedNet(lib, lib.poses[1]);
    for (std::size_t k = 0; k < single.size(); ++k) EXPECT_NEAR(single[k].y, direct[k].y, 1e-15);
}

TEST(PoseField, AmplitudesAreWeightedSumsWithMirrorsResolved) {
    const PoseLibrary lib = test::makeTestLibrary();
    const PoseField field(lib);
    const PoseWeight mix[] = {{1, 0.5}, {2, 0.5}, {3, 1.0}};  // а, о, ь (keeps previous)
    const auto amps = field.amplitudes(mix);
    ASSERT_EQ(amps.size(), 3u);
    EXPECT_DOUBLE_EQ(amps[0].beta0, 0.5 * -0.6 + 0.5 * -0.3);  // jaw
    EXPECT_DOUBLE_EQ(amps[0].r0, 0.5 * 0.05 + 0.5 * 0.1);
    EXPECT_DOUBLE_EQ(amps[1].alpha0, 0.5 * 0.3 + 0.5 * -0.2);     // corner_left
    EXPECT_DOUBLE_EQ(amps[2].alpha0, -(0.5 * 0.3 + 0.5 * -0.2));  // its mirror
    EXPECT_DOUBLE_EQ(amps[2].beta0, 0.5 * 0.1);
    EXPECT_DOUBLE_EQ(amps[2].r0, 0.5 * 0.02);
    EXPECT_FALSE(amps[0].sigma.has_value());
}

TEST(PoseField, RejectsPoseIndicesOutsideTheLibrary) {
    const PoseField field(test::makeTestLibrary());
    std::vector<Spherical> out;
    const PoseWeight bad[] = {{4, 1.0}};
    EXPECT_THROW(field.sphericalNet(bad, out), std::out_of_range);
    const PoseWeight negative[] = {{-1, 1.0}};
    EXPECT_THROW(field.amplitudes(negative), std::out_of_range);
    EXPECT_THROW(field.displacement(7), std::out_of_range);
    EXPECT_EQ(field.library().poses.size(), 4u);
}

}  // namespace
}  // namespace articula
