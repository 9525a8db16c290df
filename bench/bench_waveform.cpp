// The editor's waveform (editor/audio/waveform.hpp) on a 60 s line at 48 kHz: the block summary
// made once per clip, and the per-pixel columns redone when the view or the width changes
// (scrubbing and playback redraw the cached columns: no work here).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "audio/waveform.hpp"

namespace {

std::shared_ptr<const articula::AudioClip> sixtySeconds() {
    auto clip = std::make_shared<articula::AudioClip>();
    clip->sampleRate = 48000;
    clip->samples.resize(60 * 48000);
    for (std::size_t k = 0; k < clip->samples.size(); ++k)
        clip->samples[k] = float(0.5 * std::sin(double(k) * 0.05) * std::sin(double(k) * 1e-4));
    return clip;
}

void BM_WaveformSummary60s(benchmark::State& state) {
    const auto clip = sixtySeconds();
    for (auto _ : state) {
        articula::editor::WaveformSummary summary(clip);
        benchmark::DoNotOptimize(summary);
    }
}
BENCHMARK(BM_WaveformSummary60s)->Unit(benchmark::kMillisecond);

// The whole 60 s line in `range(0)` pixel columns (the default window's timeline: 1,256).
void BM_WaveformColumns60s(benchmark::State& state) {
    const articula::editor::WaveformSummary summary(sixtySeconds());
    const int width = int(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(summary.columns(0.0, 60.0, width));
}
BENCHMARK(BM_WaveformColumns60s)->Arg(1256)->Arg(3840)->Unit(benchmark::kMicrosecond);

}  // namespace
