#include "slider_range.hpp"

#include <algorithm>
#include <cmath>

namespace articula::editor {
namespace {

constexpr double kMaxSeconds = 60.0;  // the loader's limit of any time
// "Any finite number": the largest a float slider can hold.
constexpr double kAnyFinite = double(std::numeric_limits<float>::max());
// The smallest positive value a slider of a "> 0" value can show.
constexpr double kPositive = 1e-4;

}  // namespace

ValueRange hardLimit(SliderParameter p) {
    switch (p) {
        case SliderParameter::Alpha0:
        case SliderParameter::Beta0:
        case SliderParameter::R0:
            return {-kAnyFinite, kAnyFinite};
        case SliderParameter::Sigma:
            return {kPositive, kAnyFinite};
        case SliderParameter::PoseDuration:
            return {kPositive, kMaxSeconds};
        case SliderParameter::Pause:
            return {0.0, kMaxSeconds};
    }
    return {-kAnyFinite, kAnyFinite};
}

ValueRange softRange(SliderParameter p) {
    switch (p) {
        case SliderParameter::Alpha0:
        case SliderParameter::Beta0:
            return {-1.0, 1.0};
        case SliderParameter::R0:
            return {-0.25, 0.25};
        case SliderParameter::Sigma:
            return {0.2, 8.0};
        case SliderParameter::PoseDuration:
            return {0.02, 1.0};
        case SliderParameter::Pause:
            return {0.0, 1.0};
    }
    return {-1.0, 1.0};
}

ValueRange sliderRange(double value, ValueRange soft, ValueRange hard) {
    ValueRange r = soft;
    if (!std::isfinite(value)) return r;
    const bool symmetric = soft.min == -soft.max;
    // At most ~130 doublings reach a float's range from any soft range of a sane size.
    for (int k = 0; k < 200; ++k) {
        const bool lowShort = value <= r.min && r.min > hard.min;
        const bool highShort = value >= r.max && r.max < hard.max;
        if (!lowShort && !highShort) break;
        const double span = r.max - r.min;
        if (symmetric) {
            r.max = std::min(hard.max, r.max * 2.0);
            r.min = std::max(hard.min, r.min * 2.0);
        } else if (highShort) {
            r.max = std::min(hard.max, r.min + 2.0 * span);
        } else {
            // Towards a positive lower limit, halve; else extend by the span.
            r.min = std::max(hard.min, r.min > 0.0 ? r.min * 0.5 : r.max - 2.0 * span);
        }
    }
    r.min = std::max(r.min, hard.min);
    r.max = std::min(r.max, hard.max);
    // A value outside the hard limit (which a library cannot hold) is still shown.
    r.min = std::min(r.min, value);
    r.max = std::max(r.max, value);
    return r;
}

ValueRange sliderRange(SliderParameter p, double value) {
    return sliderRange(value, softRange(p), hardLimit(p));
}

}  // namespace articula::editor
