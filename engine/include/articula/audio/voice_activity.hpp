#pragma once
// Where a recording is silent: an energy voice-activity detector. The aligner turns the
// silences into rest (lead-in, tail) and pauses (mid-sentence), so a breath the actor takes
// where the text has no comma still closes the mouth.
//
// A frame (spectral_features.hpp, energyDb) is speech when its energy is above a threshold
// set from the clip itself: the noise floor (the 10th percentile of the frame energies) plus
// `marginDb`, but never below the loudest frame minus `rangeDb`, never above it minus
// `minSpeechBelowPeakDb`. A hangover smooths the decision: speech runs shorter than
// `minSpeechSeconds` become silence, then silences shorter than `minSilenceSeconds` become
// speech (stops and short closures inside a word are not pauses).
#include <vector>

#include "articula/audio/spectral_features.hpp"

namespace articula {

struct VoiceActivityOptions {
    double marginDb = 12.0;
    double rangeDb = 45.0;
    // 20, not 25: a quiet recording (LibriVox 0880 peaks at -21 dBFS over a -50 dBFS floor)
    // put the threshold on its noise floor and found no silence at all.
    double minSpeechBelowPeakDb = 20.0;
    double minSpeechSeconds = 0.04;
    double minSilenceSeconds = 0.1;  // a silence of 0.1 s shows rest (issue 21)
};

struct TimeSpan {
    double start = 0.0, end = 0.0;  // seconds
};

struct VoiceActivity {
    double thresholdDb = 0.0;
    std::vector<bool> speech;        // per feature frame
    std::vector<TimeSpan> silences;  // maximal silent runs (after smoothing), in order

    // True when the frame at `seconds` is speech (false outside the clip).
    bool speechAt(double seconds, double hopSeconds) const;
};

VoiceActivity detectVoiceActivity(const SpectralFeatures& features,
                                  const VoiceActivityOptions& options = {});

}  // namespace articula
