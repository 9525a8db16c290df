#include "articula/align/minimum_durations.hpp"

#include <algorithm>

namespace articula {
namespace {

// Phonemes [first, end) as one span, lengthened by `missing` seconds at the expense of the
// touching phoneme before `first` or after `end - 1` (the one with more to spare), each
// neighbour keeping `keep`.
void lengthen(Alignment& a, std::size_t first, std::size_t end, double missing, double keep) {
    auto& ph = a.phonemes;
    const bool hasBefore = first > 0 && ph[first - 1].end >= ph[first].start - 1e-9;
    const bool hasAfter = end < ph.size() && ph[end].start <= ph[end - 1].end + 1e-9;
    const double gapBefore = ph[first].start - (first > 0 ? ph[first - 1].end : 0.0);
    const double gapAfter = (end < ph.size() ? ph[end].start : a.duration) - ph[end - 1].end;
    const double spareBefore =
        std::max(0.0, hasBefore ? ph[first - 1].end - ph[first - 1].start - keep : gapBefore);
    const double spareAfter =
        std::max(0.0, hasAfter ? ph[end].end - ph[end].start - keep : gapAfter);
    double after = 0, before = 0;
    if (spareAfter >= spareBefore) {
        after = std::min(missing, spareAfter);
        before = std::min(missing - after, spareBefore);
    } else {
        before = std::min(missing, spareBefore);
        after = std::min(missing - before, spareAfter);
    }
    ph[end - 1].end += after;
    if (hasAfter) ph[end].start += after;
    ph[first].start -= before;
    if (hasBefore) ph[first - 1].end -= before;
}

}  // namespace

void enforceMinimumDurations(Alignment& a, double minPhoneme, double minWord) {
    auto& ph = a.phonemes;
    // Runs of touching short phonemes grow together (each one's neighbour is short too), then
    // share the run's span equally.
    auto isShort = [&](std::size_t k) { return ph[k].end - ph[k].start < minPhoneme - 1e-9; };
    for (std::size_t k = 0; k < ph.size();) {
        if (!isShort(k)) {
            ++k;
            continue;
        }
        std::size_t end = k + 1;
        while (end < ph.size() && isShort(end) && ph[end].start <= ph[end - 1].end + 1e-9) ++end;
        const double missing =
            minPhoneme * static_cast<double>(end - k) - (ph[end - 1].end - ph[k].start);
        if (missing > 1e-9) lengthen(a, k, end, missing, minPhoneme);
        const double from = ph[k].start,
                     each = (ph[end - 1].end - from) / static_cast<double>(end - k);
        for (std::size_t j = k; j < end; ++j) {
            ph[j].start = from + each * static_cast<double>(j - k);
            ph[j].end =
                j + 1 == end ? ph[end - 1].end : from + each * static_cast<double>(j - k + 1);
        }
        k = end;
    }
    for (std::size_t k = 0; k < ph.size();) {
        std::size_t end = k;
        while (end < ph.size() && ph[end].word == ph[k].word) ++end;
        if (ph[k].word >= 0) {
            const double missing = minWord - (ph[end - 1].end - ph[k].start);
            if (missing > 1e-9) lengthen(a, k, end, missing, minPhoneme);
        }
        k = end;
    }
    for (AlignedWord& w : a.words) w.start = w.end = -1;
    for (const AlignedPhoneme& p : ph) {
        if (p.word < 0 || static_cast<std::size_t>(p.word) >= a.words.size()) continue;
        AlignedWord& w = a.words[static_cast<std::size_t>(p.word)];
        if (w.start < 0) w.start = p.start;
        w.start = std::min(w.start, p.start);
        w.end = std::max(w.end, p.end);
    }
    for (AlignedWord& w : a.words)
        if (w.start < 0) w.start = w.end = 0;
}

}  // namespace articula
