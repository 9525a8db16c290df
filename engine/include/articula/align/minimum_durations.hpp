#pragma once
// No phoneme, and no word, collapses (issue 21: "young man", "been made" aligned to 0-3 ms in
// connected speech made their closures vanish): a phoneme shorter than `minPhonemeSeconds`,
// then a word shorter than `minWordSeconds`, takes the time it lacks from the longer of its
// touching neighbours, moving the boundary between them, as far as that neighbour can spare
// (it keeps its own minimum). Phonemes stay in order and contiguous where they were.
#include "articula/align/forced_alignment.hpp"

namespace articula {

void enforceMinimumDurations(Alignment& alignment, double minPhonemeSeconds = 0.015,
                             double minWordSeconds = 0.04);

}  // namespace articula
