// The editor's pick visibility: which of the default head's 1200 control points the camera
// sees past the surface (box-select, click-pick), at the editor's 160x120 sampling.
#include <benchmark/benchmark.h>

#include <glm/vec3.hpp>

#include "articula/head/head_model.hpp"
#include "articula/surface/surface_occlusion.hpp"

namespace {

using namespace articula;

void BM_OcclusionBuild(benchmark::State& state) {
    const HeadModel head = makeDefaultHead();
    const Tessellator sampling(head.spec, 160, 120);
    const std::vector<float> vertices = sampling.evaluate(toCartesian(head.rest));
    for (auto _ : state) {
        SurfaceOcclusion occlusion(sampling, vertices);
        benchmark::DoNotOptimize(&occlusion);
    }
}
BENCHMARK(BM_OcclusionBuild)->Unit(benchmark::kMicrosecond);

// One pass over every control point from the front camera: the cost of a box-select.
void BM_OcclusionControlPoints(benchmark::State& state) {
    const HeadModel head = makeDefaultHead();
    const std::vector<glm::dvec3> net = toCartesian(head.rest);
    const Tessellator sampling(head.spec, 160, 120);
    const SurfaceOcclusion occlusion(sampling, sampling.evaluate(net));
    const glm::dvec3 eye(0.0, -0.05, 4.2);
    int seen = 0;
    for (auto _ : state) {
        seen = 0;
        for (const auto& p : net) seen += occlusion.visible(eye, p, 0.02);
        benchmark::DoNotOptimize(seen);
    }
    state.counters["seen"] = seen;
    state.counters["points"] = double(net.size());
}
BENCHMARK(BM_OcclusionControlPoints)->Unit(benchmark::kMillisecond);

}  // namespace
