#pragma once
// A small, valid pose library for the editing tests (commands, document, recovery), and exact
// comparison of libraries.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "articula/head/pose_library.hpp"
#include "articula/library/library_io.hpp"

namespace articula::testing {

inline constexpr double kTestPi = 3.14159265358979323846;

// 8 x 6 bicubic net on a unit sphere, column 4 the midline (alpha 0), column 0 the seam.
// Muscles: jaw (on the midline), corner_L and its twin corner_R, brow. Poses: rest, а, о,
// ь (keeps the previous shape). Alias ё -> о. Valid (it loads without issues).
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
    // In the form a file reads back to (landmark order, 9 significant digits), so that a
    // library saved and loaded again compares equal to it exactly.
    LoadResult canonical = parseLibrary(serializeLibrary(lib), "editing-test.json");
    if (!canonical.ok()) throw std::logic_error(canonical.formatted());
    return std::move(*canonical.library);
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

// A fresh directory under the test temp dir, removed with everything in it at the end.
class TempDir {
  public:
    TempDir() {
        std::string pattern = ::testing::TempDir() + "articula-editing-XXXXXX";
        if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ec);
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

  private:
    std::string path_;
};

// Sets (or, with nullopt, unsets) an environment variable for the scope.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
        if (const char* old = getenv(name)) old_ = old;
        if (value)
            setenv(name, value->c_str(), 1);
        else
            unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_)
            setenv(name_.c_str(), old_->c_str(), 1);
        else
            unsetenv(name_.c_str());
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

  private:
    std::string name_;
    std::optional<std::string> old_;
};

inline std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

}  // namespace articula::testing
