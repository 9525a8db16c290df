#pragma once
// Per-sample reporting shared by the tessellation benchmarks: items_per_second is
// samples/s (BENCH.md), and time_per_sample (CPU seconds per sample, printed as e.g.
// "2.1ns") alongside for reading by eye.
#include <benchmark/benchmark.h>

namespace articula::bench {

inline void setPerSampleCounters(benchmark::State& state, int samples) {
    state.SetItemsProcessed(static_cast<int64_t>(samples) * state.iterations());
    state.counters["time_per_sample"] = benchmark::Counter(
        samples, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace articula::bench
