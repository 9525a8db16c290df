#include "articula/align/bilabial_closures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "articula/audio/audio_file.hpp"

namespace articula {
namespace {

constexpr int kRate = 16000;
constexpr double kHop = 0.0025;
constexpr std::size_t kWindow = 160;  // 10 ms

// dB of the first difference's energy, frame k centred at k * kHop.
std::vector<float> highPassEnergyDb(const AudioClip& clip16k) {
    const auto& x = clip16k.samples;
    const auto hop = static_cast<std::size_t>(kHop * kRate);
    const std::size_t frames = x.size() / hop + 1;
    std::vector<float> out(frames);
    for (std::size_t k = 0; k < frames; ++k) {
        const long long centre = static_cast<long long>(k * hop);
        double sum = 0;
        for (std::size_t n = 0; n < kWindow; ++n) {
            const long long i =
                centre - static_cast<long long>(kWindow / 2) + static_cast<long long>(n);
            if (i < 1 || i >= static_cast<long long>(x.size())) continue;
            const double d = x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(i - 1)];
            sum += d * d;
        }
        out[k] = static_cast<float>(10.0 * std::log10(sum / kWindow + 1e-14));
    }
    return out;
}

void recomputeWords(Alignment& a) {
    std::vector<bool> seen(a.words.size(), false);
    for (const AlignedPhoneme& p : a.phonemes) {
        if (p.word < 0 || static_cast<std::size_t>(p.word) >= a.words.size()) continue;
        AlignedWord& w = a.words[static_cast<std::size_t>(p.word)];
        if (!seen[static_cast<std::size_t>(p.word)]) {
            seen[static_cast<std::size_t>(p.word)] = true;
            w.start = p.start;
            w.end = p.end;
        }
        w.start = std::min(w.start, p.start);
        w.end = std::max(w.end, p.end);
    }
}

}  // namespace

bool isBilabialClosure(std::string_view m) {
    if (m.empty() || (m[0] != 'p' && m[0] != 'b' && m[0] != 'm')) return false;
    return m.size() == 1 || !std::isalpha(static_cast<unsigned char>(m[1]));
}

std::size_t placeBilabialClosures(Alignment& a, const AudioClip& recording, const ClosureOptions& o,
                                  const std::vector<AlignmentAnchor>& anchors) {
    if (recording.samples.empty() || a.phonemes.empty()) return 0;
    const AudioClip clip = recording.sampleRate == kRate ? recording : resampled(recording, kRate);
    const std::vector<float> e = highPassEnergyDb(clip);
    const auto last = static_cast<long long>(e.size()) - 1;
    auto frameAt = [&](double t) {
        return std::clamp(static_cast<long long>(std::lround(t / kHop)), 0LL, last);
    };
    std::size_t found = 0;
    for (std::size_t k = 0; k < a.phonemes.size(); ++k) {
        AlignedPhoneme& p = a.phonemes[k];
        if (!isBilabialClosure(p.mnemonic)) continue;
        if (std::any_of(anchors.begin(), anchors.end(), [&](const AlignmentAnchor& an) {
                return an.phoneme == k || an.phoneme == k + 1;
            }))
            continue;
        // Bounds: the neighbours keep a minimum length.
        const double lo = k > 0 ? a.phonemes[k - 1].start + o.minPhonemeSeconds : 0.0;
        const double hi =
            k + 1 < a.phonemes.size() ? a.phonemes[k + 1].end - o.minPhonemeSeconds : a.duration;
        if (!(hi - lo > 2 * kHop)) continue;
        const long long from = frameAt(std::max(lo, p.start - o.searchSeconds));
        const long long to = frameAt(std::min(hi, p.end + o.searchSeconds));
        if (to <= from) continue;
        long long dip = from;
        for (long long i = from; i <= to; ++i)
            if (e[static_cast<std::size_t>(i)] < e[static_cast<std::size_t>(dip)]) dip = i;
        const float floorDb = e[static_cast<std::size_t>(dip)];
        const long long reachLo = frameAt(std::max(lo, p.start - o.reachSeconds));
        const long long reachHi = frameAt(std::min(hi, p.end + o.reachSeconds));
        float before = floorDb, after = floorDb;
        for (long long i = reachLo; i <= dip; ++i)
            before = std::max(before, e[static_cast<std::size_t>(i)]);
        for (long long i = dip; i <= reachHi; ++i)
            after = std::max(after, e[static_cast<std::size_t>(i)]);
        // An edge moves only where the signal shows it: after another closure or a nasal
        // ("and mister": n d m) the lips' shutting is not heard, their opening still is.
        const bool shuts = before - floorDb >= o.minDepthDb;
        const bool opens = after - floorDb >= o.minDepthDb;
        if (!shuts && !opens) continue;
        const float closeAt = 0.5f * (floorDb + before), openAt = 0.5f * (floorDb + after);
        long long s = dip, r = dip;
        while (s > reachLo && e[static_cast<std::size_t>(s - 1)] < closeAt) --s;
        while (r < reachHi && e[static_cast<std::size_t>(r)] < openAt) ++r;
        // A window centred on an instant is already loud a few ms before a rise reaches that
        // instant and still loud a few ms after a fall: the lips shut where the half-window
        // after the crossing frame's centre begins and open where the half-window before
        // it ends, so a closure never opens before its burst (nor shuts after the fall).
        constexpr double kHalfWindow = 0.5 * kWindow / kRate;
        double start = shuts ? std::max(lo, s * kHop - kHalfWindow) : p.start;
        double release = opens ? std::min(hi, r * kHop + kHalfWindow) : p.end;
        if (release - start > o.maxClosureSeconds) start = release - o.maxClosureSeconds;
        if (!(release - start >= o.minPhonemeSeconds)) continue;
        const double oldStart = p.start, oldEnd = p.end;
        p.start = start;
        p.end = release;
        if (k > 0) {
            AlignedPhoneme& prev = a.phonemes[k - 1];
            if (prev.end >= oldStart - 1e-9 || prev.end > start) prev.end = start;
        }
        if (k + 1 < a.phonemes.size()) {
            AlignedPhoneme& next = a.phonemes[k + 1];
            if (next.start <= oldEnd + 1e-9 || next.start < release) next.start = release;
        }
        ++found;
    }
    recomputeWords(a);
    return found;
}

}  // namespace articula
