#pragma once
// A small, valid pose library for the editing tests (commands, document, recovery), and exact
// comparison of libraries.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "articula/library_io.hpp"
#include "articula/pose_library.hpp"

namespace articula::testing {

inline constexpr double kTestPi = 3.14159265358979323846;

// 8 x 6 bicubic net on a unit sphere, column 4 the midline (alpha 0), column 0 the seam.
// Muscles: jaw (on the midline), corner_L and its twin corner_R, brow. Poses: rest, а, о,
// ь (keeps the previous shape). Alias ё -> о.
inline PoseLibrary editingTestLibrary() {
    PoseLibrary lib;
    lib.name = "test";
    lib.author = "tests";
    lib.license = "CC0-1.0";
    lib.language = "ru";
    lib.alphabet = "аоьё";
    lib.head.spec = {8, 6, 4, 4};
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 8; ++i)
            lib.head.rest.push_back({2 * kTestPi * i / 8 - kTestPi, -1.2 + 2.4 * j / 5, 1.0});
    const char* names[] = {
        landmark::kUpperLip,      landmark::kLowerLip,        landmark::kUpperLipInner,
        landmark::kLowerLipInner, landmark::kMouthCornerLeft, landmark::kMouthCornerRight,
        landmark::kChin,          landmark::kNoseTip};
    double v = 0.2;
    for (const char* n : names) lib.head.landmarks.push_back({n, 0.5, v += 0.05});

    Muscle jaw{"jaw", "opens the mouth", 4.0, 1.0, 1.5, {}, ""};
    jaw.mask.rows = {0, 2};
    Muscle cornerL{"corner_L", "", 5.0, 2.0, 1.0, {}, ""};
    cornerL.mask.columns = {5, 7};
    Muscle cornerR{"corner_R", "", 0.0, 0.0, 1.0, {}, "corner_L"};
    Muscle brow{"brow", "", 3.5, 4.0, 2.0, {}, ""};
    lib.muscles = {jaw, cornerL, cornerR, brow};

    Pose rest;
    rest.key = kRestPoseKey;
    Pose a;
    a.key = "а";
    a.label = "a";
    a.muscles["jaw"] = {0.0, -0.3, 0.0, {}};
    a.muscles["corner_L"] = {0.1, 0.0, 0.0, {}};
    Pose o;
    o.key = "о";
    o.muscles["corner_L"] = {-0.1, 0.0, 0.05, 2.0};
    o.duration = 0.25;
    Pose soft;
    soft.key = "ь";
    soft.keepsPrevious = true;
    lib.poses = {rest, a, o, soft};
    lib.aliases["ё"] = "о";
    return lib;
}

// Muscles compared field by field, exactly (the file does not store a twin's own geometry).
inline void expectSameMuscles(const PoseLibrary& a, const PoseLibrary& b) {
    ASSERT_EQ(a.muscles.size(), b.muscles.size());
    for (std::size_t k = 0; k < a.muscles.size(); ++k) {
        const Muscle &x = a.muscles[k], &y = b.muscles[k];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.description, y.description);
        EXPECT_EQ(x.centerI, y.centerI) << x.name;
        EXPECT_EQ(x.centerJ, y.centerJ) << x.name;
        EXPECT_EQ(x.sigma, y.sigma) << x.name;
        EXPECT_EQ(x.mask.rows, y.mask.rows) << x.name;
        EXPECT_EQ(x.mask.columns, y.mask.columns) << x.name;
        EXPECT_EQ(x.mirrorOf, y.mirrorOf) << x.name;
    }
}

// Same library: identical serialized text (every saved field), exactly equal rest net and
// muscles (beyond the file's 9 significant digits).
inline void expectSameLibrary(const PoseLibrary& a, const PoseLibrary& b) {
    EXPECT_EQ(serializeLibrary(a), serializeLibrary(b));
    ASSERT_EQ(a.head.rest.size(), b.head.rest.size());
    for (std::size_t k = 0; k < a.head.rest.size(); ++k) {
        EXPECT_EQ(a.head.rest[k].alpha, b.head.rest[k].alpha) << k;
        EXPECT_EQ(a.head.rest[k].beta, b.head.rest[k].beta) << k;
        EXPECT_EQ(a.head.rest[k].r, b.head.rest[k].r) << k;
    }
    expectSameMuscles(a, b);
}

}  // namespace articula::testing
