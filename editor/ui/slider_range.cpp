#include "ui/slider_range.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "articula/library/library_rules.hpp"

namespace articula::editor {
namespace {

rules::Parameter ruleParameter(SliderParameter p) {
    switch (p) {
        case SliderParameter::Alpha0:
            return rules::Parameter::Alpha0;
        case SliderParameter::Beta0:
            return rules::Parameter::Beta0;
        case SliderParameter::R0:
            return rules::Parameter::R0;
        case SliderParameter::Sigma:
            return rules::Parameter::Sigma;
        case SliderParameter::PoseDuration:
            return rules::Parameter::Duration;
        case SliderParameter::Pause:
            return rules::Parameter::Pause;
    }
    return rules::Parameter::Alpha0;
}

}  // namespace

ValueRange hardLimit(SliderParameter p) {
    const rules::Range r = rules::sliderLimits(ruleParameter(p)).hard;
    return {r.min, r.max};
}

ValueRange softRange(SliderParameter p) {
    const rules::Range r = rules::sliderLimits(ruleParameter(p)).soft;
    return {r.min, r.max};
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

double fromSlider(float value) {
    if (!std::isfinite(value)) return double(value);
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, value);  // shortest
    if (ec != std::errc()) return double(value);
    double out = double(value);
    std::from_chars(text, end, out);  // locale-free, as to_chars
    return out;
}

}  // namespace articula::editor
