// The heat map's weights (muscle_influence.hpp) against the bell of MODEL.md §3.
#include "articula/head/muscle_influence.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "editing_test_library.hpp"

namespace articula {
namespace {

using testing::editingTestLibrary;

// exp(-d^2 / (2 sigma^2)): the bell normalised to 1 at its centre.
double bell(double d, double sigma) {
    return std::exp(-d * d / (2 * sigma * sigma));
}

TEST(MuscleInfluence, ControlWeightsAreTheNormalisedBellWithMasks) {
    const PoseLibrary lib = editingTestLibrary();  // 8 x 6 net
    const int jaw = lib.muscleIndex("jaw");        // centre (4, 1), sigma 1.5, rows 0..2
    const std::vector<double> w = muscleControlWeights(lib, jaw);
    ASSERT_EQ(w.size(), 48u);
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 8; ++i) {
            const double expected =
                j <= 2 ? bell(std::abs(i - 4.0), 1.5) * bell(j - 1.0, 1.5) : 0.0;
            EXPECT_NEAR(w[i + 8 * j], expected, 1e-12) << i << "," << j;
        }
    EXPECT_NEAR(w[4 + 8 * 1], 1.0, 1e-12);
}

TEST(MuscleInfluence, WrapsAtTheSeamAndFollowsSigmaOverrides) {
    PoseLibrary lib = editingTestLibrary();
    lib.muscles[lib.muscleIndex("brow")].centerI = 0.5;  // next to the seam, no mask
    const int brow = lib.muscleIndex("brow");
    const std::vector<double> w = muscleControlWeights(lib, brow);
    EXPECT_NEAR(w[7 + 8 * 4], bell(1.5, 2.0), 1e-12)
        << "column 7 is 1.5 steps away across the seam";
    const std::vector<double> narrow = muscleControlWeights(lib, brow, 0.5);
    EXPECT_NEAR(narrow[1 + 8 * 4], bell(0.5, 0.5), 1e-12);
    EXPECT_NEAR(narrow[1 + 8 * 3], bell(0.5, 0.5) * bell(1.0, 0.5), 1e-12);
}

TEST(MuscleInfluence, TwinWeightsMirrorTheSource) {
    const PoseLibrary lib = editingTestLibrary();
    const std::vector<double> src = muscleControlWeights(lib, lib.muscleIndex("corner_L"));
    const std::vector<double> twin = muscleControlWeights(lib, lib.muscleIndex("corner_R"));
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 8; ++i)
            EXPECT_NEAR(twin[i + 8 * j], src[lib.head.mirrorColumn(i) + 8 * j], 1e-12)
                << i << "," << j;
    EXPECT_GT(*std::max_element(twin.begin(), twin.end()), 0.9);
}

TEST(MuscleInfluence, SurfaceWeightsContractTheBasis) {
    PoseLibrary lib = editingTestLibrary();
    const Tessellator sampling(lib.head.spec, 24, 10);
    // A bell far wider than the net weighs every control point 1: partition of unity gives
    // 1 at every sample.
    const int brow = lib.muscleIndex("brow");
    const std::vector<float> flat = muscleSurfaceInfluence(lib, brow, sampling, 1e6);
    ASSERT_EQ(flat.size(), std::size_t(sampling.vertexCount()));
    for (float x : flat) EXPECT_NEAR(x, 1.0f, 1e-5f);
    // A real bell: values in [0, 1], largest near the centre's (u, v), zero where the rows mask
    // leaves every control point of the span out.
    const int jaw = lib.muscleIndex("jaw");
    const std::vector<float> w = muscleSurfaceInfluence(lib, jaw, sampling);
    for (float x : w) {
        EXPECT_GE(x, 0.0f);
        EXPECT_LE(x, 1.0f);
    }
    const auto best = std::max_element(w.begin(), w.end()) - w.begin();
    EXPECT_NEAR(sampling.sampleU(int(best % 24)), 0.5, 1.0 / 24 + 1e-12) << "the midline column";
    EXPECT_EQ(w[12 + 24 * 9], 0.0f) << "the top row is outside the jaw's rows 0..2";
}

TEST(MuscleInfluence, RefusesBadArguments) {
    const PoseLibrary lib = editingTestLibrary();
    EXPECT_THROW(muscleControlWeights(lib, -1), std::out_of_range);
    EXPECT_THROW(muscleControlWeights(lib, 4), std::out_of_range);
    const Tessellator other(SurfaceSpec{10, 6, 4, 4}, 12, 8);
    EXPECT_THROW(muscleSurfaceInfluence(lib, 0, other), std::invalid_argument);
}

}  // namespace
}  // namespace articula
