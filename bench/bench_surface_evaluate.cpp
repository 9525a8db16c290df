// BM_SurfaceEvaluate: the canonical head workloads (BENCH.md) through the exact double
// evaluator BSplineSurface::evaluate, one call per sample, for information (it also
// computes second derivatives, which tessellation does not need).
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>
#include <vector>

#include "articula/surface/bspline_surface.hpp"
#include "articula/surface/tessellator.hpp"
#include "head_workload.hpp"
#include "per_sample_counter.hpp"

namespace articula::bench {
namespace {

void BM_SurfaceEvaluate(benchmark::State& state, HeadWorkload w) {
    const std::vector<glm::dvec3> net = headNet(w);
    std::vector<float> out(static_cast<std::size_t>(kFloatsPerVertex) * w.samples());
    for (auto _ : state) {
        const BSplineSurface surface(w.spec(), net);  // the net changes every frame
        float* o = out.data();
        for (int b = 0; b < w.sv; ++b)
            for (int a = 0; a < w.su; ++a) {
                const SurfacePoint p = surface.evaluate(static_cast<double>(a) / w.su,
                                                        static_cast<double>(b) / (w.sv - 1));
                const glm::dvec3 n = glm::normalize(glm::cross(p.du, p.dv));
                for (int q = 0; q < 3; ++q) {
                    o[q] = static_cast<float>(p.position[q]);
                    o[3 + q] = static_cast<float>(n[q]);
                }
                o += kFloatsPerVertex;
            }
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    setPerSampleCounters(state, w.samples());
}

BENCHMARK_CAPTURE(BM_SurfaceEvaluate, head40x30, kHead40x30)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SurfaceEvaluate, head80x60, kHead80x60)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace articula::bench
