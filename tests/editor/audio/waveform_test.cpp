// The waveform's columns (waveform.hpp) against a brute-force pass over the samples.
#include "audio/waveform.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace articula::editor {
namespace {

std::shared_ptr<const AudioClip> noise(std::size_t n, int rate) {
    auto clip = std::make_shared<AudioClip>();
    clip->sampleRate = rate;
    std::mt19937 gen(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    clip->samples.resize(n);
    for (float& v : clip->samples) v = u(gen);
    return clip;
}

// The extremes of samples floor(t0*rate + c*w) .. floor(t0*rate + (c+1)*w) - 1 (at least one).
WaveColumn reference(const AudioClip& clip, double t0, double t1, int count, int c) {
    const double rate = clip.sampleRate, w = (t1 - t0) * rate / count,
                 n = double(clip.samples.size());
    const double fa = std::floor(t0 * rate + c * w), fb = std::floor(t0 * rate + (c + 1) * w);
    if (fa >= n || fb < 0.0) return {};
    const std::size_t a = std::size_t(std::max(0.0, fa));
    const std::size_t b = std::size_t(std::clamp(std::max(fb, fa + 1.0), 1.0, n));
    if (b <= a) return {};
    const auto [lo, hi] = std::minmax_element(clip.samples.begin() + std::ptrdiff_t(a),
                                              clip.samples.begin() + std::ptrdiff_t(b));
    return {*lo, *hi};
}

void expectMatches(const WaveformSummary& w, double t0, double t1, int count) {
    const std::vector<WaveColumn> cols = w.columns(t0, t1, count);
    ASSERT_EQ(cols.size(), std::size_t(count));
    for (int c = 0; c < count; ++c) {
        const WaveColumn r = reference(w.clip(), t0, t1, count, c);
        ASSERT_EQ(cols[std::size_t(c)].low, r.low) << t0 << ".." << t1 << " column " << c;
        ASSERT_EQ(cols[std::size_t(c)].high, r.high) << t0 << ".." << t1 << " column " << c;
    }
}

TEST(Waveform, ColumnsAreTheExtremesOfTheirSamples) {
    const WaveformSummary w(noise(48000 * 3 + 17, 48000));
    expectMatches(w, 0.0, 3.0, 1200);    // ~120 samples a column: samples only
    expectMatches(w, 0.0, 3.0, 37);      // ~3,900 samples a column: mostly blocks
    expectMatches(w, 0.123, 2.71, 999);  // an unaligned view
    expectMatches(w, 1.0, 1.001, 200);   // narrower than a sample per column
    expectMatches(w, -0.5, 4.0, 300);    // before and past the clip: flat there
}

TEST(Waveform, AQuietStretchIsFlatAndASpikeShows) {
    auto clip = std::make_shared<AudioClip>();
    clip->sampleRate = 8000;
    clip->samples.assign(8000, 0.0f);
    clip->samples[4321] = 0.9f;  // one sample in the middle of a block
    const WaveformSummary w(clip);
    const auto cols = w.columns(0.0, 1.0, 10);
    for (int c = 0; c < 10; ++c) {
        EXPECT_EQ(cols[std::size_t(c)].low, 0.0f);
        EXPECT_EQ(cols[std::size_t(c)].high, c == 5 ? 0.9f : 0.0f) << c;
    }
}

TEST(Waveform, AnEmptyClipOrViewIsFlat) {
    const WaveformSummary empty(std::make_shared<AudioClip>());
    for (const WaveColumn& c : empty.columns(0.0, 1.0, 5)) EXPECT_EQ(c.high, 0.0f);
    const WaveformSummary w(noise(1000, 1000));
    for (const WaveColumn& c : w.columns(0.5, 0.5, 5)) EXPECT_EQ(c.high, 0.0f);
    EXPECT_TRUE(w.columns(0.0, 1.0, 0).empty());
}

}  // namespace
}  // namespace articula::editor
