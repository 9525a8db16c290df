// BM_StoreFloor: only writing the 6 output floats of every sample of the canonical head
// workloads (BENCH.md's "store floor"), so the tessellator's figure can be read against
// what the memory system allows on this machine at this moment.
#include <benchmark/benchmark.h>

#include <vector>

#include "articula/surface/tessellator.hpp"
#include "head_workload.hpp"
#include "per_sample_counter.hpp"

namespace articula::bench {
namespace {

void BM_StoreFloor(benchmark::State& state, HeadWorkload w) {
    std::vector<float> out(static_cast<std::size_t>(kFloatsPerVertex) * w.samples());
    float frame = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(frame);
        float* o = out.data();
        for (int s = 0; s < w.samples(); ++s, o += kFloatsPerVertex)
            for (int q = 0; q < kFloatsPerVertex; ++q) o[q] = frame + q;
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
        frame += 1;
    }
    setPerSampleCounters(state, w.samples());
}

BENCHMARK_CAPTURE(BM_StoreFloor, head40x30, kHead40x30)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StoreFloor, head80x60, kHead80x60)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace articula::bench
