#pragma once
// Small synthetic heads and libraries for the pose library tests, independent of the
// default head's numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "articula/head/pose_library.hpp"

namespace articula::test {

inline constexpr double kPi = 3.14159265358979323846;

// A sphere-like head: nu columns (column nu/2 faces +z, column 0 is the seam at the back),
// nv rows from beta = -1.2 to 1.2, radius 1 + 0.01 j (so rows differ), all landmarks.
inline HeadModel makeSphereHead(int nu = 12, int nv = 8, int orderU = 4, int orderV = 4) {
    HeadModel h;
    h.spec = {nu, nv, orderU, orderV};
    h.rest.resize(static_cast<std::size_t>(nu) * nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i)
            h.at(i, j) = {kPi * (2.0 * i / nu - 1.0), -1.2 + 2.4 * j / (nv - 1), 1.0 + 0.01 * j};
    h.landmarks = {{landmark::kUpperLip, 0.5, 0.45},
                   {landmark::kLowerLip, 0.5, 0.3},
                   {landmark::kUpperLipInner, 0.5, 0.4},
                   {landmark::kLowerLipInner, 0.5, 0.35},
                   {landmark::kMouthCornerLeft, 0.58, 0.37},
                   {landmark::kMouthCornerRight, 0.42, 0.37},
                   {landmark::kChin, 0.5, 0.15},
                   {landmark::kNoseTip, 0.5, 0.6}};
    return h;
}

// A library on makeSphereHead(nu, nv): a masked jaw muscle, a lip muscle with a mirror twin,
// and poses rest, "а" (jaw + corners), "о" (per-pose sigma, dominance), "ь" (keeps previous).
inline PoseLibrary makeTestLibrary(int nu = 12, int nv = 8) {
    PoseLibrary lib;
    lib.name = "test library";
    lib.author = "tests";
    lib.license = "CC0-1.0";
    lib.language = "ru";
    lib.alphabet = "аоьы";
    lib.head = makeSphereHead(nu, nv);
    Muscle jaw{"jaw", "opens the mouth", nu / 2.0, 2.0, 1.5, {}, ""};
    jaw.mask.rows = std::make_pair(0, 3);
    Muscle left{"corner_left", "", nu / 2.0 + 2.0, 3.5, 1.0, {}, ""};
    left.mask.columns = std::make_pair(nu / 2, nu / 2 + 3);
    Muscle right{"corner_right", "mirror", 0.0, 0.0, 1.0, {}, "corner_left"};
    lib.muscles = {jaw, left, right};
    Pose rest;
    rest.key = kRestPoseKey;
    Pose a;
    a.key = "а";
    a.label = "a";
    a.description = "open \"a\"";
    a.muscles["jaw"] = {0.0, -0.6, 0.05, std::nullopt};
    a.muscles["corner_left"] = {0.3, 0.1, 0.0, std::nullopt};
    Pose o;
    o.key = "о";
    o.duration = 0.25;
    o.minHold = 0.05;
    o.dominance = Dominance{0.8, 10.0, 14.0};
    o.muscles["jaw"] = {0.0, -0.3, 0.1, 2.5};
    o.muscles["corner_left"] = {-0.2, 0.0, 0.02, std::nullopt};
    Pose soft;
    soft.key = "ь";
    soft.keepsPrevious = true;
    lib.poses = {rest, a, o, soft};
    lib.aliases["ы"] = "а";
    return lib;
}

// Field-by-field equality with readable failures. Numbers compare exactly, or within a
// relative `tolerance` (a file stores 9 significant digits: use 1e-8 for memory -> file).
inline void expectSameLibrary(const PoseLibrary& a, const PoseLibrary& b, double tolerance = 0.0) {
    auto near = [tolerance](double x, double y) {
        return tolerance == 0.0 ? x == y
                                : std::fabs(x - y) <= tolerance * std::max(1.0, std::fabs(x));
    };
    EXPECT_EQ(a.formatVersion, b.formatVersion);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.author, b.author);
    EXPECT_EQ(a.license, b.license);
    EXPECT_EQ(a.language, b.language);
    EXPECT_EQ(a.alphabet, b.alphabet);
    EXPECT_TRUE(near(a.defaultDuration, b.defaultDuration))
        << a.defaultDuration << " vs " << b.defaultDuration;
    EXPECT_TRUE(near(a.pauses.word, b.pauses.word)) << a.pauses.word << " vs " << b.pauses.word;
    EXPECT_TRUE(near(a.pauses.comma, b.pauses.comma)) << a.pauses.comma << " vs " << b.pauses.comma;
    EXPECT_TRUE(near(a.pauses.sentence, b.pauses.sentence))
        << a.pauses.sentence << " vs " << b.pauses.sentence;
    EXPECT_EQ(a.unknown, b.unknown);
    EXPECT_EQ(a.fallbackPose, b.fallbackPose);
    EXPECT_EQ(a.aliases, b.aliases);
    EXPECT_EQ(a.head.spec, b.head.spec);
    ASSERT_EQ(a.head.rest.size(), b.head.rest.size());
    for (std::size_t k = 0; k < a.head.rest.size(); ++k) {
        EXPECT_TRUE(near(a.head.rest[k].alpha, b.head.rest[k].alpha))
            << a.head.rest[k].alpha << " vs " << b.head.rest[k].alpha << "net point " << k;
        EXPECT_TRUE(near(a.head.rest[k].beta, b.head.rest[k].beta))
            << a.head.rest[k].beta << " vs " << b.head.rest[k].beta << "net point " << k;
        EXPECT_TRUE(near(a.head.rest[k].r, b.head.rest[k].r))
            << a.head.rest[k].r << " vs " << b.head.rest[k].r << "net point " << k;
    }
    ASSERT_EQ(a.head.landmarks.size(), b.head.landmarks.size());
    for (std::size_t k = 0; k < a.head.landmarks.size(); ++k) {
        EXPECT_EQ(a.head.landmarks[k].name, b.head.landmarks[k].name);
        EXPECT_TRUE(near(a.head.landmarks[k].u, b.head.landmarks[k].u))
            << a.head.landmarks[k].u << " vs " << b.head.landmarks[k].u;
        EXPECT_TRUE(near(a.head.landmarks[k].v, b.head.landmarks[k].v))
            << a.head.landmarks[k].v << " vs " << b.head.landmarks[k].v;
    }
    ASSERT_EQ(a.muscles.size(), b.muscles.size());
    for (std::size_t k = 0; k < a.muscles.size(); ++k) {
        const Muscle &m = a.muscles[k], &n = b.muscles[k];
        EXPECT_EQ(m.name, n.name);
        EXPECT_EQ(m.description, n.description);
        EXPECT_TRUE(near(m.centerI, n.centerI)) << m.centerI << " vs " << n.centerI << m.name;
        EXPECT_TRUE(near(m.centerJ, n.centerJ)) << m.centerJ << " vs " << n.centerJ << m.name;
        EXPECT_TRUE(near(m.sigma, n.sigma)) << m.sigma << " vs " << n.sigma << m.name;
        EXPECT_EQ(m.mask.rows, n.mask.rows) << m.name;
        EXPECT_EQ(m.mask.columns, n.mask.columns) << m.name;
        EXPECT_EQ(m.mirrorOf, n.mirrorOf);
    }
    ASSERT_EQ(a.poses.size(), b.poses.size());
    for (std::size_t k = 0; k < a.poses.size(); ++k) {
        const Pose &p = a.poses[k], &q = b.poses[k];
        EXPECT_EQ(p.key, q.key);
        EXPECT_EQ(p.label, q.label);
        EXPECT_EQ(p.description, q.description);
        EXPECT_TRUE(p.duration.has_value() == q.duration.has_value() &&
                    (!p.duration || near(*p.duration, *q.duration)))
            << p.key;
        EXPECT_TRUE(p.minHold.has_value() == q.minHold.has_value() &&
                    (!p.minHold || near(*p.minHold, *q.minHold)))
            << p.key;
        EXPECT_EQ(p.dominance.has_value(), q.dominance.has_value()) << p.key;
        if (p.dominance && q.dominance) {
            EXPECT_TRUE(near(p.dominance->strength, q.dominance->strength))
                << p.dominance->strength << " vs " << q.dominance->strength;
            EXPECT_TRUE(near(p.dominance->rise, q.dominance->rise))
                << p.dominance->rise << " vs " << q.dominance->rise;
            EXPECT_TRUE(near(p.dominance->decay, q.dominance->decay))
                << p.dominance->decay << " vs " << q.dominance->decay;
        }
        EXPECT_EQ(p.keepsPrevious, q.keepsPrevious) << p.key;
        ASSERT_EQ(p.muscles.size(), q.muscles.size()) << p.key;
        for (const auto& [name, act] : p.muscles) {
            ASSERT_TRUE(q.muscles.count(name)) << p.key << " " << name;
            const MuscleActivation& other = q.muscles.at(name);
            EXPECT_TRUE(near(act.alpha0, other.alpha0))
                << act.alpha0 << " vs " << other.alpha0 << p.key << " " << name;
            EXPECT_TRUE(near(act.beta0, other.beta0))
                << act.beta0 << " vs " << other.beta0 << p.key << " " << name;
            EXPECT_TRUE(near(act.r0, other.r0))
                << act.r0 << " vs " << other.r0 << p.key << " " << name;
            EXPECT_TRUE(act.sigma.has_value() == other.sigma.has_value() &&
                        (!act.sigma || near(*act.sigma, *other.sigma)))
                << p.key << " " << name;
        }
    }
}

}  // namespace articula::test
