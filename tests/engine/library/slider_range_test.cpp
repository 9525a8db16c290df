// The slider ranges of library_rules.hpp: a soft range that widens to contain its value and
// never goes beyond the rules' hard limits, which every value inside is allowed by.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "articula/library/library_rules.hpp"

namespace articula::rules {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The rule that decides a parameter's values.
std::string ruleFor(Parameter p, double x) {
    switch (p) {
        case Parameter::Alpha0:
        case Parameter::Beta0:
            return checkAngularAmplitude(x);
        case Parameter::R0:
            return checkRadialAmplitude(x);
        case Parameter::Sigma:
            return checkSigma(x);
        case Parameter::Duration:
            return checkDuration(x);
        case Parameter::MinHold:
        case Parameter::Pause:
            return checkHoldOrPause(x);
    }
    return "unknown parameter";
}

constexpr Parameter kAll[] = {Parameter::Alpha0, Parameter::Beta0,    Parameter::R0,
                              Parameter::Sigma,  Parameter::Duration, Parameter::MinHold,
                              Parameter::Pause};

TEST(SoftRange, StaysSoftWhileTheValueIsInside) {
    const Range soft{-1, 1}, hard{-20, 20};
    EXPECT_EQ(softRange(0.0, soft, hard), soft);
    EXPECT_EQ(softRange(1.0, soft, hard), soft);  // at the end: a drag there does not run away
    EXPECT_EQ(softRange(-1.0, soft, hard), soft);
}

TEST(SoftRange, WidensByDoublingAndStaysSymmetric) {
    const Range soft{-1, 1}, hard{-20, 20};
    EXPECT_EQ(softRange(-1.25, soft, hard), (Range{-2, 2}));  // the shipped а's beta0
    EXPECT_EQ(softRange(2.5, soft, hard), (Range{-4, 4}));
    EXPECT_EQ(softRange(17.0, soft, hard), (Range{-20, 20}));  // 32 capped at the hard limit
    EXPECT_EQ(softRange(20.0, soft, hard), (Range{-20, 20}));
}

TEST(SoftRange, AsymmetricRangesWidenOnTheValuesSide) {
    const Range soft{0.2, 8}, hard{0.01, 256};
    EXPECT_EQ(softRange(9.0, soft, hard), (Range{0.2, 16}));
    EXPECT_EQ(softRange(0.15, soft, hard), (Range{0.1, 8}));
    EXPECT_EQ(softRange(0.0125, soft, hard), (Range{0.0125, 8}));
    EXPECT_EQ(softRange(0.011, soft, hard), (Range{0.01, 8}));  // 0.00625 capped
    EXPECT_EQ(softRange(0.01, soft, hard), (Range{0.01, 8}));
    // A lower bound at 0 widening to negative values jumps to the hard limit.
    EXPECT_EQ(softRange(-3.0, Range{0, 2}, Range{-10, 10}), (Range{-10, 2}));
}

TEST(SoftRange, NaNAndValuesBeyondTheHardLimit) {
    const Range soft{-1, 1}, hard{-20, 20};
    EXPECT_EQ(softRange(kNaN, soft, hard), soft);
    EXPECT_EQ(softRange(25.0, soft, hard), hard);
    EXPECT_EQ(softRange(-std::numeric_limits<double>::infinity(), soft, hard), hard);
    // A soft range larger than the hard one is cut to it.
    EXPECT_EQ(softRange(0.0, Range{-50, 50}, hard), hard);
}

TEST(SliderLimits, ReachTheShippedLibrarysValues) {
    // The inspector's old fixed ranges (±1, ±0.25) could not show these (issue item 7).
    EXPECT_TRUE(sliderRange(Parameter::Beta0, -1.25).contains(-1.25));
    EXPECT_TRUE(sliderRange(Parameter::R0, 0.28).contains(0.28));
    EXPECT_TRUE(sliderRange(Parameter::R0, 0.42).contains(0.42));
    EXPECT_EQ(sliderRange(Parameter::R0, 0.26), (Range{-0.5, 0.5}));
}

TEST(SliderLimits, EveryRangeContainsItsValueAndOnlyAllowedValues) {
    for (Parameter p : kAll) {
        const SliderLimits l = sliderLimits(p);
        SCOPED_TRACE(static_cast<int>(p));
        // The hard range's ends are allowed; just beyond them (where the rules' limits are
        // closed) not.
        EXPECT_EQ(ruleFor(p, l.hard.min), "");
        EXPECT_EQ(ruleFor(p, l.hard.max), "");
        EXPECT_NE(ruleFor(p, std::nextafter(l.hard.max, 1e300)), "");
        EXPECT_TRUE(l.hard.contains(l.soft.min) && l.hard.contains(l.soft.max));
        // Any allowed value is inside its slider's range, which stays inside the hard one.
        for (double t = 0.0; t <= 1.0; t += 1.0 / 64) {
            const double x = l.hard.min + t * (l.hard.max - l.hard.min);
            const Range r = sliderRange(p, x);
            EXPECT_TRUE(r.contains(x)) << x;
            EXPECT_TRUE(l.hard.contains(r.min) && l.hard.contains(r.max)) << x;
            EXPECT_EQ(ruleFor(p, x), "") << x;
        }
    }
}

}  // namespace
}  // namespace articula::rules
