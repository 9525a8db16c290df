#pragma once
// The range a slider of a library value shows. Every parameter has a soft range (where the
// values usually are, so a drag is fine-grained) and a hard limit (what a library may hold).
// The shown range starts at the soft range and widens, doubling, until it holds the value with
// room to spare, but never past the hard limit: a slider always contains its value, and
// dragging to the end, releasing and dragging again reaches the hard limit.
#include <limits>

namespace articula::editor {

enum class SliderParameter {
    Alpha0,        // a pose's α0 of a muscle (radians)
    Beta0,         // β0 (radians)
    R0,            // r0 (head units)
    Sigma,         // a muscle's or a pose's σ (grid steps)
    PoseDuration,  // a pose's or the library's default duration (seconds)
    Pause,         // the library's pauses (seconds)
};

struct ValueRange {
    double min = 0.0, max = 0.0;
    bool contains(double v) const { return v >= min && v <= max; }
};

// What a library may hold: the rules' hard limit (library_rules.hpp's sliderLimits, the
// same bounds the loader and every command check).
ValueRange hardLimit(SliderParameter p);
// Where the values usually are (the rules' soft range: the shipped libraries' values fit).
ValueRange softRange(SliderParameter p);

// The range a slider shows for `value`: softRange widened (each end doubling away from the
// other, symmetric ranges staying symmetric) until the value lies inside it and short of the
// widened end (a value at the end widens it once more, so releasing at the end gives room to
// go on), clipped to hardLimit.
ValueRange sliderRange(SliderParameter p, double value);
ValueRange sliderRange(double value, ValueRange soft, ValueRange hard);

// A slider's float as the double a library stores: the shortest decimal that reads back as
// the same float (0.451f -> 0.451, not 0.45100000500679016), so a saved library carries no
// float noise. Non-finite values pass through.
double fromSlider(float value);

}  // namespace articula::editor
