// The slider limits of library_rules.hpp: every value inside a hard range is allowed by the
// rules, just beyond it not, and the soft range lies inside it. (How a slider widens from the
// soft range is the editor's: tests/editor/ui/slider_range_test.cpp.)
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
        // Every value inside the hard range is allowed.
        for (double t = 0.0; t <= 1.0; t += 1.0 / 64) {
            const double x = l.hard.min + t * (l.hard.max - l.hard.min);
            EXPECT_EQ(ruleFor(p, x), "") << x;
        }
        // No slider value that is not a number is allowed (a NaN compares false with both
        // ends, so a range check alone would let it through).
        EXPECT_NE(ruleFor(p, kNaN), "");
        EXPECT_FALSE(l.hard.contains(kNaN));
    }
}

}  // namespace
}  // namespace articula::rules
