// The inspector's slider ranges (slider_range.hpp): they hold every value, widen towards the
// hard limit, and hold every value of the shipped library.
#include "ui/slider_range.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "articula/library/library_io.hpp"

namespace articula::editor {
namespace {

TEST(SliderRange, ASoftValueKeepsTheSoftRange) {
    const ValueRange r = sliderRange(SliderParameter::Beta0, 0.4);
    EXPECT_EQ(r.min, -1.0);
    EXPECT_EQ(r.max, 1.0);
    const ValueRange d = sliderRange(SliderParameter::PoseDuration, 0.2);
    EXPECT_EQ(d.min, 0.02);
    EXPECT_EQ(d.max, 1.0);
}

TEST(SliderRange, WidensByDoublingUntilTheValueIsInside) {
    // а's β0 in ru.json, and о's r0.
    ValueRange r = sliderRange(SliderParameter::Beta0, -1.25);
    EXPECT_EQ(r.min, -2.0);
    EXPECT_EQ(r.max, 2.0);
    r = sliderRange(SliderParameter::R0, 0.28);
    EXPECT_EQ(r.min, -0.5);
    EXPECT_EQ(r.max, 0.5);
    // A value at the end widens the range once more: released there, the next drag goes on.
    r = sliderRange(SliderParameter::Alpha0, 1.0);
    EXPECT_EQ(r.max, 2.0);
    r = sliderRange(SliderParameter::Alpha0, 2.0);
    EXPECT_EQ(r.max, 4.0);
    // One-sided ranges widen the side the value is on.
    r = sliderRange(SliderParameter::Sigma, 9.0);
    EXPECT_EQ(r.min, 0.2);
    EXPECT_EQ(r.max, 0.2 + 2 * 7.8);
    r = sliderRange(SliderParameter::Sigma, 0.15);
    EXPECT_EQ(r.min, 0.1);
    EXPECT_EQ(r.max, 8.0);
}

TEST(SliderRange, StopsAtTheHardLimit) {
    // Durations: at most a minute, the loader's limit.
    ValueRange r = sliderRange(SliderParameter::PoseDuration, 59.0);
    EXPECT_EQ(r.max, 60.0);
    EXPECT_TRUE(r.contains(59.0));
    r = sliderRange(SliderParameter::PoseDuration, 60.0);
    EXPECT_EQ(r.max, 60.0);
    // Pauses may be 0 (and the soft range, the rules' [0, 2] s, already starts there).
    r = sliderRange(SliderParameter::Pause, 0.0);
    EXPECT_EQ(r.min, 0.0);
    EXPECT_EQ(r.max, 2.0);
    // Amplitudes stop at the rules' limit (|beta0| <= 20), not at a float's range.
    r = sliderRange(SliderParameter::Beta0, 19.0);
    EXPECT_EQ(r.max, 20.0);
    EXPECT_EQ(r.min, -20.0);
    // A custom soft range and hard limit.
    r = sliderRange(7.0, {-1.0, 1.0}, {-5.0, 5.0});
    EXPECT_EQ(r.min, -5.0);
    EXPECT_EQ(r.max, 7.0);  // outside the limit (no library holds it), still shown
}

TEST(SliderRange, HoldsEveryValueOfTheShippedLibrary) {
    const LoadResult loaded = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
    ASSERT_TRUE(loaded.ok()) << loaded.formatted();
    const PoseLibrary& lib = *loaded.library;
    int checked = 0;
    for (const Pose& p : lib.poses) {
        if (p.duration) {
            EXPECT_TRUE(
                sliderRange(SliderParameter::PoseDuration, *p.duration).contains(*p.duration));
        }
        for (const auto& [name, a] : p.muscles) {
            for (auto [param, v] : {std::pair{SliderParameter::Alpha0, a.alpha0},
                                    std::pair{SliderParameter::Beta0, a.beta0},
                                    std::pair{SliderParameter::R0, a.r0}}) {
                const ValueRange r = sliderRange(param, v);
                EXPECT_TRUE(r.contains(v)) << p.key << " " << name << " " << v;
                EXPECT_LT(v, r.max) << "a value at the end leaves no room to drag on";
                ++checked;
            }
            if (a.sigma) {
                EXPECT_TRUE(sliderRange(SliderParameter::Sigma, *a.sigma).contains(*a.sigma));
            }
        }
    }
    EXPECT_GT(checked, 100);
}

TEST(SliderRange, ASliderFloatIsStoredAsItsShortestDecimal) {
    EXPECT_EQ(fromSlider(0.451f), 0.451);  // not 0.45100000500679016
    EXPECT_EQ(fromSlider(-1.25f), -1.25);
    EXPECT_EQ(fromSlider(0.1f), 0.1);
    EXPECT_EQ(fromSlider(3e-5f), 3e-5);
    for (float f : {0.451f, 1.0f / 3.0f, 123.456f, -0.0175f})
        EXPECT_EQ(float(fromSlider(f)), f);  // the same float back
    EXPECT_TRUE(std::isnan(fromSlider(std::numeric_limits<float>::quiet_NaN())));
}

}  // namespace
}  // namespace articula::editor
