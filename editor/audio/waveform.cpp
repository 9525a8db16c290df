#include "audio/waveform.hpp"

#include <algorithm>
#include <cmath>

namespace articula::editor {

WaveformSummary::WaveformSummary(std::shared_ptr<const AudioClip> clip) : clip_(std::move(clip)) {
    if (!clip_) clip_ = std::make_shared<const AudioClip>();
    const std::vector<float>& s = clip_->samples;
    blocks_.resize((s.size() + kBlock - 1) / kBlock);
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
        const auto first = s.begin() + std::ptrdiff_t(b * kBlock);
        const auto last = s.begin() + std::ptrdiff_t(std::min(s.size(), (b + 1) * kBlock));
        const auto [lo, hi] = std::minmax_element(first, last);
        blocks_[b] = {*lo, *hi};
    }
}

std::vector<WaveColumn> WaveformSummary::columns(double t0, double t1, int count) const {
    std::vector<WaveColumn> out(std::size_t(std::max(0, count)));
    const std::vector<float>& s = clip_->samples;
    if (out.empty() || s.empty() || clip_->sampleRate <= 0 || !(t1 > t0)) return out;
    const double rate = clip_->sampleRate, perColumn = (t1 - t0) * rate / count;
    const double n = double(s.size());
    for (int c = 0; c < count; ++c) {
        // Samples [a, b) of the column (at least the one under its left edge).
        const double fa = std::floor(t0 * rate + c * perColumn);
        const double fb = std::floor(t0 * rate + (c + 1) * perColumn);
        if (fa >= n || fb < 0.0) continue;
        const std::size_t a = std::size_t(std::max(0.0, fa));
        const std::size_t b = std::size_t(std::clamp(std::max(fb, fa + 1.0), 1.0, n));
        if (b <= a) continue;
        float lo = s[a], hi = s[a];
        std::size_t k = a;
        // Samples up to the first block edge, whole blocks, then the samples after the last.
        const std::size_t firstBlock = (a + kBlock - 1) / kBlock, lastBlock = b / kBlock;
        if (firstBlock < lastBlock) {
            for (; k < firstBlock * kBlock; ++k) lo = std::min(lo, s[k]), hi = std::max(hi, s[k]);
            for (std::size_t blk = firstBlock; blk < lastBlock; ++blk)
                lo = std::min(lo, blocks_[blk].low), hi = std::max(hi, blocks_[blk].high);
            k = lastBlock * kBlock;
        }
        for (; k < b; ++k) lo = std::min(lo, s[k]), hi = std::max(hi, s[k]);
        out[std::size_t(c)] = {lo, hi};
    }
    return out;
}

}  // namespace articula::editor
