// BM_OCCT_Adaptor / BM_OCCT_BSpline: the canonical head workloads (BENCH.md) through
// OpenCASCADE, for the comparison articula-bench prints at the end. Same surface, same
// samples, same 6 floats per sample (position, normalize(D1U x D1V)) in the same order.
//
// OpenCASCADE setup (BENCH.md): nu poles in u, nu + 1 knots 0..nu of multiplicity 1,
// UPeriodic; v clamped with the knots of articula's ClampedBasis. OCCT's pole c is centred
// at U = c - 1 (1-based poles, first knot 0) where articula's column c is centred at
// u = c/nu, so U = u*nu - 1, wrapped into [0, nu). Each benchmark first checks that OCCT
// and articula agree on every sample and aborts otherwise.
//
// The OCCT surface is built once outside the timed loop (favouring OCCT: articula's
// tessellator re-reads the net every iteration).
#ifdef ARTICULA_BENCH_OCCT

#include <benchmark/benchmark.h>

#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "articula/surface/bspline_basis.hpp"
#include "articula/surface/tessellator.hpp"
#include "head_workload.hpp"
#include "per_sample_counter.hpp"

namespace articula::bench {
namespace {

struct OcctHead {
    opencascade::handle<Geom_BSplineSurface> surface;
    std::vector<double> u, v;  // OCCT parameter of each sample column / row
};

OcctHead makeOcctHead(const HeadWorkload& w, const std::vector<glm::dvec3>& net) {
    TColgp_Array2OfPnt poles(1, w.nu, 1, w.nv);
    for (int j = 0; j < w.nv; ++j)
        for (int i = 0; i < w.nu; ++i) {
            const glm::dvec3& p = net[i + w.nu * j];
            poles.SetValue(i + 1, j + 1, gp_Pnt(p.x, p.y, p.z));
        }
    TColStd_Array1OfReal uKnots(1, w.nu + 1);
    TColStd_Array1OfInteger uMults(1, w.nu + 1);
    for (int i = 0; i <= w.nu; ++i) uKnots(i + 1) = i, uMults(i + 1) = 1;
    // articula's clamped knot vector, as distinct values with multiplicities.
    std::vector<double> distinct;
    std::vector<int> mults;
    for (double k : clampedKnots(w.nv, 4)) {
        if (!distinct.empty() && distinct.back() == k)
            ++mults.back();
        else
            distinct.push_back(k), mults.push_back(1);
    }
    const int nk = static_cast<int>(distinct.size());
    TColStd_Array1OfReal vKnots(1, nk);
    TColStd_Array1OfInteger vMults(1, nk);
    for (int k = 0; k < nk; ++k) vKnots(k + 1) = distinct[k], vMults(k + 1) = mults[k];

    OcctHead head;
    head.surface = new Geom_BSplineSurface(poles, uKnots, vKnots, uMults, vMults, 3, 3,
                                           /*UPeriodic=*/true, /*VPeriodic=*/false);
    for (int a = 0; a < w.su; ++a) {
        const double U = static_cast<double>(a) * w.nu / w.su - 1.0;
        head.u.push_back(U < 0 ? U + w.nu : U);
    }
    for (int b = 0; b < w.sv; ++b) head.v.push_back(static_cast<double>(b) / (w.sv - 1));
    return head;
}

// Samples the grid in output order (vertex a + su*b) through any OCCT D1.
template <class Surface>
void sampleGrid(const Surface& surface, const OcctHead& head, float* out) {
    gp_Pnt p;
    gp_Vec du, dv;
    for (const double v : head.v)
        for (const double u : head.u) {
            surface.D1(u, v, p, du, dv);
            gp_Vec n = du.Crossed(dv);
            const double len = n.Magnitude();
            if (len > 0) n /= len;
            out[0] = static_cast<float>(p.X());
            out[1] = static_cast<float>(p.Y());
            out[2] = static_cast<float>(p.Z());
            out[3] = static_cast<float>(n.X());
            out[4] = static_cast<float>(n.Y());
            out[5] = static_cast<float>(n.Z());
            out += kFloatsPerVertex;
        }
}

// The comparison is only meaningful if both evaluate the same surface at the same points.
void checkSameSurface(const char* what, const HeadWorkload& w, const std::vector<float>& occt,
                      const std::vector<glm::dvec3>& net) {
    const std::vector<float> ours = Tessellator(w.spec(), w.su, w.sv).evaluate(net);
    double worstP = 0, worstN = 0;
    for (std::size_t s = 0; s < ours.size(); s += kFloatsPerVertex)
        for (int q = 0; q < kFloatsPerVertex; ++q) {
            const double d = std::abs(static_cast<double>(ours[s + q]) - occt[s + q]);
            (q < 3 ? worstP : worstN) = std::max(q < 3 ? worstP : worstN, d);
        }
    if (worstP > 1e-5 || worstN > 1e-4) {
        std::fprintf(stderr,
                     "articula-bench: %s does not evaluate the same surface as articula "
                     "(largest position difference %.3g, normal difference %.3g); the OCCT "
                     "setup or the u mapping is wrong\n",
                     what, worstP, worstN);
        std::abort();
    }
}

template <bool kAdaptor>
void BM_OCCT(benchmark::State& state, HeadWorkload w) {
    const std::vector<glm::dvec3> net = headNet(w);
    const OcctHead head = makeOcctHead(w, net);
    const GeomAdaptor_Surface adaptor(head.surface);  // caches the current span's polynomial
    const Geom_BSplineSurface& bspline = *head.surface;
    std::vector<float> out(static_cast<std::size_t>(kFloatsPerVertex) * w.samples());
    const auto run = [&] {
        if constexpr (kAdaptor)
            sampleGrid(adaptor, head, out.data());
        else
            sampleGrid(bspline, head, out.data());
    };
    run();
    checkSameSurface(kAdaptor ? "GeomAdaptor_Surface::D1" : "Geom_BSplineSurface::D1", w, out, net);
    for (auto _ : state) {
        run();
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    setPerSampleCounters(state, w.samples());
}

void BM_OCCT_Adaptor(benchmark::State& state, HeadWorkload w) {
    BM_OCCT<true>(state, w);
}
void BM_OCCT_BSpline(benchmark::State& state, HeadWorkload w) {
    BM_OCCT<false>(state, w);
}

BENCHMARK_CAPTURE(BM_OCCT_Adaptor, head40x30, kHead40x30)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OCCT_Adaptor, head80x60, kHead80x60)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OCCT_BSpline, head40x30, kHead40x30)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OCCT_BSpline, head80x60, kHead80x60)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace articula::bench

#endif  // ARTICULA_BENCH_OCCT
