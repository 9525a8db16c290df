// No phoneme or word collapses (minimum_durations.hpp): "young man" aligned to 0-3 ms.
#include "articula/align/minimum_durations.hpp"

#include <gtest/gtest.h>

namespace articula {
namespace {

TEST(MinimumDurations, ACollapsedWordTakesTimeFromItsLongerNeighbour) {
    Alignment a;
    a.duration = 1.0;
    a.words = {AlignedWord{"young", 0, 5, 0, 0, 1}, AlignedWord{"man", 6, 3, 0, 0, 1}};
    // "young" j V N, "man" m a n: m and a collapsed at 0.500, n long.
    a.phonemes = {AlignedPhoneme{"j", 0.30, 0.40, 0},  AlignedPhoneme{"V", 0.40, 0.48, 0},
                  AlignedPhoneme{"N", 0.48, 0.50, 0},  AlignedPhoneme{"m", 0.50, 0.50, 1},
                  AlignedPhoneme{"a", 0.50, 0.501, 1}, AlignedPhoneme{"n", 0.501, 0.80, 1}};
    enforceMinimumDurations(a, 0.015, 0.04);
    for (std::size_t k = 0; k < a.phonemes.size(); ++k) {
        EXPECT_GE(a.phonemes[k].end - a.phonemes[k].start, 0.015 - 1e-9) << k;
        if (k > 0) {
            EXPECT_GE(a.phonemes[k].start, a.phonemes[k - 1].end - 1e-9) << k;
        }
    }
    for (const AlignedWord& w : a.words) EXPECT_GE(w.end - w.start, 0.04 - 1e-9) << w.text;
    EXPECT_DOUBLE_EQ(a.phonemes.front().start, 0.30);
    EXPECT_DOUBLE_EQ(a.phonemes.back().end, 0.80);
}

}  // namespace
}  // namespace articula
