// BM_Tessellate: the canonical head workloads (BENCH.md) through articula::Tessellator,
// positions and unit normals, 6 floats per sample into a caller-owned array.
#include <benchmark/benchmark.h>

#include <vector>

#include "articula/surface/tessellator.hpp"
#include "head_workload.hpp"
#include "per_sample_counter.hpp"

namespace articula::bench {
namespace {

void BM_Tessellate(benchmark::State& state, HeadWorkload w) {
    const Tessellator tessellator(w.spec(), w.su, w.sv);  // basis weights: outside the loop
    std::vector<glm::dvec3> net = headNet(w);
    std::vector<float> out(static_cast<std::size_t>(kFloatsPerVertex) * w.samples());
    for (auto _ : state) {
        // The net "changes every frame": make the compiler assume it was rewritten, so
        // nothing derived from it can be hoisted out of the loop.
        benchmark::DoNotOptimize(net.data());
        benchmark::ClobberMemory();
        tessellator.evaluate(net, out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    setPerSampleCounters(state, w.samples());
}

BENCHMARK_CAPTURE(BM_Tessellate, head40x30, kHead40x30)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Tessellate, head80x60, kHead80x60)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace articula::bench
