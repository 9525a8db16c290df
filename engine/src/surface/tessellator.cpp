#include "articula/surface/tessellator.hpp"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <stdexcept>
#include <string>
#include <utility>

// The kernel's vector helpers are inlined into one function per instruction set (at -O0 the
// rsqrt estimates stay calls, but between functions of the same target), so GCC's notes
// that passing vectors changes with the target do not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace articula {
namespace {

// ---- The SIMD kernel ----
//
// Written once with GCC/Clang vector extensions for L lanes (L consecutive samples of a row)
// and compiled per instruction set: L = 16 for x86-64-v4 (AVX-512), 8 for x86-64-v3
// (AVX2 + FMA), 4 for baseline x86-64 (SSE2) and any other target. The widest the CPU
// supports is picked at run time (pickKernel), so the build flags stay portable.
//
// Per sample row b, the net is first contracted in v (rows firstV[b].. of the net, which
// the caller has converted to float with its columns unrolled across the u seam) into a
// "curve" of 6 float arrays: position and d/dv. Then every chunk of L samples contracts
// `width` consecutive curve columns with per-lane weights (zero where a column is outside a
// lane's span), which gives position, d/du and d/dv in registers; the normal is computed
// and all 6 outputs are interleaved and stored, with no intermediate arrays.

// Clang 14 (the fuzz build) knows no "x86-64-v3"/"v4" in __builtin_cpu_supports: baseline only.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ARTICULA_X86_DISPATCH 1  // kernels for x86-64-v3 and v4 besides the baseline one
#endif

template <int L>
struct Vec {
    typedef float F __attribute__((vector_size(4 * L)));
    typedef int I __attribute__((vector_size(4 * L)));
};

template <int L>
[[gnu::always_inline]] inline typename Vec<L>::F load(const float* p) {
    typename Vec<L>::F v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

template <int L>
[[gnu::always_inline]] inline void store(float* p, const typename Vec<L>::F& v) {
    std::memcpy(p, &v, sizeof v);
}

template <int L>
struct Mask {
    int m[L];
};

// The mask is a template argument by value (a structural type): computed by a constexpr
// function, with no variable templates (clang warns about the ones a build instantiates
// nowhere: the 16-lane masks when there is no AVX-512 kernel).
template <int L, Mask<L> kMask, std::size_t... Is>
[[gnu::always_inline]] inline typename Vec<L>::F shuffle(const typename Vec<L>::F& a,
                                                         const typename Vec<L>::F& b,
                                                         std::index_sequence<Is...>) {
    return __builtin_shufflevector(a, b, kMask.m[Is]...);
}

// Lane j of every 128-bit group g takes element 4g + E of a (S = 0) or b (S = 1): the
// in-lane shuffles (unpcklps, shufps) every x86 vector width has.
template <int L, int S0, int E0, int S1, int E1, int S2, int E2, int S3, int E3>
consteval Mask<L> inLaneMask() {
    Mask<L> r{};
    const int s[4] = {S0, S1, S2, S3}, e[4] = {E0, E1, E2, E3};
    for (int g = 0; g < L / 4; ++g)
        for (int j = 0; j < 4; ++j) r.m[4 * g + j] = s[j] * L + 4 * g + e[j];
    return r;
}

template <int L, int S0, int E0, int S1, int E1, int S2, int E2, int S3, int E3>
[[gnu::always_inline]] inline typename Vec<L>::F inLane(const typename Vec<L>::F& a,
                                                        const typename Vec<L>::F& b) {
    return shuffle<L, inLaneMask<L, S0, E0, S1, E1, S2, E2, S3, E3>()>(
        a, b, std::make_index_sequence<L>{});
}

// 128-bit group g of the result is group SC[2g + 1] of a (SC[2g] = 0) or b (SC[2g] = 1).
template <int L, int... SC>
consteval Mask<L> groupsMask() {
    static_assert(sizeof...(SC) == 2 * (L / 4));
    const int sc[] = {SC...};
    Mask<L> r{};
    for (int g = 0; g < L / 4; ++g)
        for (int j = 0; j < 4; ++j) r.m[4 * g + j] = sc[2 * g] * L + 4 * sc[2 * g + 1] + j;
    return r;
}

template <int L, int... SC>
[[gnu::always_inline]] inline typename Vec<L>::F groups(const typename Vec<L>::F& a,
                                                        const typename Vec<L>::F& b) {
    return shuffle<L, groupsMask<L, SC...>()>(a, b, std::make_index_sequence<L>{});
}

// Writes L samples of (px, py, pz, nx, ny, nz) interleaved: 6*L floats at out.
template <int L>
[[gnu::always_inline]] inline void storeInterleaved(float* out, const typename Vec<L>::F (&v)[6]) {
    using F = typename Vec<L>::F;
    // Within each 128-bit group (4 samples): a 4x4 transpose of px..nx and pairs of ny, nz,
    // recombined into the 6 groups of 4 floats the 4 samples occupy in the output.
    const F t0 = inLane<L, 0, 0, 1, 0, 0, 1, 1, 1>(v[0], v[1]);   // px0 py0 px1 py1
    const F t1 = inLane<L, 0, 2, 1, 2, 0, 3, 1, 3>(v[0], v[1]);   // px2 py2 px3 py3
    const F t2 = inLane<L, 0, 0, 1, 0, 0, 1, 1, 1>(v[2], v[3]);   // pz0 nx0 pz1 nx1
    const F t3 = inLane<L, 0, 2, 1, 2, 0, 3, 1, 3>(v[2], v[3]);   // pz2 nx2 pz3 nx3
    const F b01 = inLane<L, 0, 0, 1, 0, 0, 1, 1, 1>(v[4], v[5]);  // ny0 nz0 ny1 nz1
    const F b23 = inLane<L, 0, 2, 1, 2, 0, 3, 1, 3>(v[4], v[5]);  // ny2 nz2 ny3 nz3
    const F p0 = inLane<L, 0, 0, 0, 1, 1, 0, 1, 1>(t0, t2);       // px0 py0 pz0 nx0
    const F p1 = inLane<L, 0, 0, 0, 1, 1, 2, 1, 3>(b01, t0);      // ny0 nz0 px1 py1
    const F p2 = inLane<L, 0, 2, 0, 3, 1, 2, 1, 3>(t2, b01);      // pz1 nx1 ny1 nz1
    const F p3 = inLane<L, 0, 0, 0, 1, 1, 0, 1, 1>(t1, t3);       // px2 py2 pz2 nx2
    const F p4 = inLane<L, 0, 0, 0, 1, 1, 2, 1, 3>(b23, t1);      // ny2 nz2 px3 py3
    const F p5 = inLane<L, 0, 2, 0, 3, 1, 2, 1, 3>(t3, b23);      // pz3 nx3 ny3 nz3
    if constexpr (L == 4) {
        const F o[6] = {p0, p1, p2, p3, p4, p5};
        std::memcpy(out, o, sizeof o);
    } else if constexpr (L == 8) {
        // Stored as 128-bit halves: measured faster than recombining them with vperm2f128.
        typedef float H __attribute__((vector_size(16)));
        const F p[6] = {p0, p1, p2, p3, p4, p5};
        for (int k = 0; k < 6; ++k) {
            const H lo = __builtin_shufflevector(p[k], p[k], 0, 1, 2, 3);
            const H hi = __builtin_shufflevector(p[k], p[k], 4, 5, 6, 7);
            std::memcpy(out + 4 * k, &lo, 16);
            std::memcpy(out + 24 + 4 * k, &hi, 16);
        }
    } else {
        static_assert(L == 16);
        // Output vector m holds groups 4m..4m+3 of the stream p0.g p1.g .. p5.g, g = 0..3.
        const F u0 = groups<16, 0, 0, 1, 0, 0, 2, 1, 2>(p0, p1);  // p0.0 p1.0 p0.2 p1.2
        const F w0 = groups<16, 0, 0, 1, 0, 0, 2, 1, 2>(p2, p3);
        const F u1 = groups<16, 0, 0, 1, 0, 0, 2, 1, 2>(p4, p5);
        const F w1 = groups<16, 0, 1, 1, 1, 0, 3, 1, 3>(p0, p1);
        const F u2 = groups<16, 0, 1, 1, 1, 0, 3, 1, 3>(p2, p3);
        const F w2 = groups<16, 0, 1, 1, 1, 0, 3, 1, 3>(p4, p5);
        const F o[6] = {
            groups<16, 0, 0, 0, 1, 1, 0, 1, 1>(u0, w0), groups<16, 0, 0, 0, 1, 1, 0, 1, 1>(u1, w1),
            groups<16, 0, 0, 0, 1, 1, 0, 1, 1>(u2, w2), groups<16, 0, 2, 0, 3, 1, 2, 1, 3>(u0, w0),
            groups<16, 0, 2, 0, 3, 1, 2, 1, 3>(u1, w1), groups<16, 0, 2, 0, 3, 1, 2, 1, 3>(u2, w2)};
        std::memcpy(out, o, sizeof o);
    }
}

// The hardware estimates of 1/sqrt at full width (relative error < 3.7e-4, resp. 2^-14). They
// are not always_inline: the kernel template that calls them has the default target and
// only becomes AVX once inlined into tessellateV3 / V4, where these then inline too.
#ifdef ARTICULA_X86_DISPATCH
typedef float F8 __attribute__((vector_size(32)));
typedef float F16 __attribute__((vector_size(64)));
[[gnu::target("arch=x86-64-v3")]] inline F8 rsqrtEstimateV3(F8 x) {
    return __builtin_ia32_rsqrtps256(x);
}
[[gnu::target("arch=x86-64-v4")]] inline F16 rsqrtEstimateV4(F16 x) {
    return __builtin_ia32_rsqrt14ps512_mask(x, x, static_cast<unsigned short>(0xffff));
}
#endif

// 1/sqrt(x) for x >= FLT_MIN to about 2e-7 relative, without a division: the hardware
// estimate (SSE's rsqrtps on 4 lanes, which every x86-64 has, or the above) or elsewhere the
// classic bit-level one (< 3.5e-2), then Newton steps, each of which squares the error.
template <int L>
[[gnu::always_inline]] inline typename Vec<L>::F rsqrt(const typename Vec<L>::F& x) {
    using F = typename Vec<L>::F;
    constexpr int kSteps = 1;
    F y;
#ifdef ARTICULA_X86_DISPATCH
    if constexpr (L == 16)
        y = rsqrtEstimateV4(x);
    else if constexpr (L == 8)
        y = rsqrtEstimateV3(x);
    else
        y = __builtin_ia32_rsqrtps(x);
#elif defined(__SSE__)
    static_assert(L == 4);
    y = __builtin_ia32_rsqrtps(x);
#else
    using I = typename Vec<L>::I;
    y = std::bit_cast<F>(0x5f375a86 - (std::bit_cast<I>(x) >> 1));
    y = y * (1.5f - 0.5f * x * y * y);
    y = y * (1.5f - 0.5f * x * y * y);
#endif
    const F h = 0.5f * x;
    for (int step = 0; step < kSteps; ++step) y = y * (1.5f - h * y * y);
    return y;
}

// A chunk is L consecutive samples of a row: it reads curve columns [column, column + width)
// with the width * 2L weights at `weights` (per column L value weights, then L d/du
// weights) and has `lanes` samples (L except for the last chunk of a row, whose other lanes
// repeat its last sample and are not stored).
using Chunk = detail::TessellatorChunk;

}  // namespace

struct detail::TessellatorJob {
    const float* net;  // x, y, z: 3 blocks of nv rows of `stride` unrolled columns
    int nv, stride, kv, sv;
    const float* wv;      // [b*kv + k]
    const float* dwv;     // [b*kv + k]
    const int* firstV;    // [b]
    const Chunk* chunks;  // covering one row, in order
    int chunkCount;
    const float* weights;
    float* curve;  // scratch: 6 arrays of `stride`
    float* out;
    float degenerate2;             // |du x dv|^2 at or below this: degenerate
    unsigned char* degenerateRow;  // [b], set to 1 when row b has a degenerate sample
};

namespace {

using KernelJob = detail::TessellatorJob;

template <int L>
[[gnu::always_inline]] inline void tessellateKernel(const KernelJob& job) {
    using F = typename Vec<L>::F;
    using I = typename Vec<L>::I;
    const int stride = job.stride, kv = job.kv;
    float* const curve = job.curve;
    float* out = job.out;
    for (int b = 0; b < job.sv; ++b) {
        const float* wv = job.wv + b * kv;
        const float* dwv = job.dwv + b * kv;
        for (int q = 0; q < 3; ++q) {
            const float* rows = job.net + (static_cast<std::size_t>(q) * job.nv + job.firstV[b]) *
                                              static_cast<std::size_t>(stride);
            for (int e = 0; e < stride; e += L) {
                F p{}, d{};
                for (int k = 0; k < kv; ++k) {
                    const F x = load<L>(rows + k * stride + e);
                    p += wv[k] * x;
                    d += dwv[k] * x;
                }
                store<L>(curve + q * stride + e, p);
                store<L>(curve + (q + 3) * stride + e, d);
            }
        }
        I degenerate{};
        for (int c = 0; c < job.chunkCount; ++c) {
            const Chunk& ch = job.chunks[c];
            const float* w = job.weights + ch.weights;
            const float* col = curve + ch.column;
            F p[3] = {}, du[3] = {}, dv[3] = {};
            for (int k = 0; k < ch.width; ++k, w += 2 * L, ++col) {
                const F wu = load<L>(w), dwu = load<L>(w + L);
                for (int q = 0; q < 3; ++q) {
                    const float cq = col[q * stride], dq = col[(q + 3) * stride];
                    p[q] += wu * cq;
                    du[q] += dwu * cq;
                    dv[q] += wu * dq;
                }
            }
            const F nx = du[1] * dv[2] - du[2] * dv[1];
            const F ny = du[2] * dv[0] - du[0] * dv[2];
            const F nz = du[0] * dv[1] - du[1] * dv[0];
            F len2 = nx * nx + ny * ny + nz * nz;
            degenerate |= len2 <= job.degenerate2;
            len2 = len2 > FLT_MIN ? len2 : FLT_MIN;  // a zero normal stays zero, not NaN
            const F inv = rsqrt<L>(len2);
            const F v[6] = {p[0], p[1], p[2], nx * inv, ny * inv, nz * inv};
            if (ch.lanes == L) {
                storeInterleaved<L>(out, v);
            } else {  // the row's last chunk: do not write past the row (or the buffer)
                float tail[kFloatsPerVertex * L];
                storeInterleaved<L>(tail, v);
                std::memcpy(out, tail, sizeof(float) * kFloatsPerVertex * ch.lanes);
            }
            out += kFloatsPerVertex * ch.lanes;
        }
        bool any = false;
        for (int l = 0; l < L; ++l) any |= degenerate[l] != 0;
        job.degenerateRow[b] = any;
    }
}

using KernelFn = detail::TessellatorKernel;

void tessellateBaseline(const KernelJob& job) {
    tessellateKernel<4>(job);
}

// Plain functions behind a pointer picked once per Tessellator (no ifunc), so this also works
// in sanitizer builds.
#ifdef ARTICULA_X86_DISPATCH
[[gnu::target("arch=x86-64-v3")]] void tessellateV3(const KernelJob& job) {
    tessellateKernel<8>(job);
}
[[gnu::target("arch=x86-64-v4")]] void tessellateV4(const KernelJob& job) {
    tessellateKernel<16>(job);
}
#endif

struct Kernel {
    KernelFn fn;
    int lanes;
};

Kernel pickKernel() {
#ifdef ARTICULA_X86_DISPATCH
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v4")) return {tessellateV4, 16};
    if (__builtin_cpu_supports("x86-64-v3")) return {tessellateV3, 8};
#endif
    return {tessellateBaseline, 4};
}

}  // namespace

Tessellator::Tessellator(SurfaceSpec spec, int su, int sv) : spec_(spec), su_(su), sv_(sv) {
    if (auto e = checkSurfaceSpec(spec); !e.empty()) throw std::invalid_argument(e);
    if (su < 3 || sv < 2 || su > 4096 || sv > 4096)
        throw std::invalid_argument("tessellation " + std::to_string(su) + "x" +
                                    std::to_string(sv) +
                                    " is out of range (su in 3..4096, sv in 2..4096)");
    const Kernel kernel = pickKernel();
    kernel_ = kernel.fn;
    lanes_ = kernel.lanes;
    const int L = lanes_;
    const PeriodicBasis bu(spec.nu, spec.orderU);
    const ClampedBasis bv(spec.nv, spec.orderV);
    const int ku = spec.orderU, kv = spec.orderV, nu = spec.nu;

    // u: the first basis function of each sample, unrolled across the seam (it wraps from
    // nu - 1 to 0 once at most), so that a sample's columns are consecutive.
    std::vector<BasisSpan> spans(su);
    std::vector<int> unrolled(su);
    for (int a = 0, wraps = 0; a < su; ++a) {
        spans[a] = bu.evaluate(sampleU(a));
        if (a > 0 && spans[a].first < spans[a - 1].first) ++wraps;
        unrolled[a] = spans[a].first + nu * wraps - spans[0].first;
    }
    const int columns = unrolled[su - 1] + ku;
    stride_ = (columns + L - 1) / L * L;
    columnOf_.resize(stride_);
    for (int e = 0; e < stride_; ++e) columnOf_[e] = (spans[0].first + e) % nu;
    for (int a0 = 0; a0 < su; a0 += L) {
        const int lanes = std::min(L, su - a0);
        Chunk ch{unrolled[a0], unrolled[a0 + lanes - 1] - unrolled[a0] + ku,
                 static_cast<int>(weights_.size()), lanes};
        weights_.resize(weights_.size() + static_cast<std::size_t>(2) * L * ch.width, 0.f);
        float* w = weights_.data() + ch.weights;
        // Lanes past the end of the row repeat its last sample, so that they are never
        // taken for degenerate ones (they are not stored).
        for (int l = 0; l < L; ++l) {
            const int a = a0 + std::min(l, lanes - 1);
            const BasisSpan& s = spans[a];
            for (int k = 0; k < ku; ++k) {
                const int c = unrolled[a] - ch.column + k;
                w[2 * L * c + l] = static_cast<float>(s.value[k]);
                w[2 * L * c + L + l] = static_cast<float>(s.d1[k]);
            }
        }
        chunks_.push_back(ch);
    }

    wv_.assign(static_cast<std::size_t>(kv) * sv, 0.f);
    dwv_ = wv_;
    firstV_.resize(sv);
    for (int b = 0; b < sv; ++b) {
        const BasisSpan s = bv.evaluate(sampleV(b));
        firstV_[b] = s.first;
        for (int k = 0; k < kv; ++k) {
            wv_[b * kv + k] = static_cast<float>(s.value[k]);
            dwv_[b * kv + k] = static_cast<float>(s.d1[k]);
        }
    }
    netF_.assign(static_cast<std::size_t>(3) * spec.nv * stride_, 0.f);
    curve_.assign(static_cast<std::size_t>(6) * stride_, 0.f);
    degenerateRow_.assign(sv, 0);
}

void Tessellator::evaluate(std::span<const glm::dvec3> net, std::span<float> out) const {
    const std::size_t want = static_cast<std::size_t>(spec_.nu) * spec_.nv;
    if (net.size() != want)
        throw std::invalid_argument("tessellator: net has " + std::to_string(net.size()) +
                                    " points, expected " + std::to_string(want));
    if (out.size() < static_cast<std::size_t>(kFloatsPerVertex) * su_ * sv_)
        throw std::invalid_argument("tessellator: output buffer too small");
    // The net in float, x/y/z apart, columns unrolled across the seam (a few thousand
    // floats: small next to the samples).
    double extent = 0.0;
    const int nu = spec_.nu, nv = spec_.nv;
    for (int j = 0; j < nv; ++j) {
        const glm::dvec3* row = net.data() + static_cast<std::size_t>(nu) * j;
        float* x = &netF_[static_cast<std::size_t>(j) * stride_];
        float* y = x + static_cast<std::size_t>(nv) * stride_;
        float* z = y + static_cast<std::size_t>(nv) * stride_;
        for (int e = 0; e < stride_; ++e) {
            const glm::dvec3& p = row[columnOf_[e]];
            x[e] = static_cast<float>(p.x);
            y[e] = static_cast<float>(p.y);
            z[e] = static_cast<float>(p.z);
        }
        for (int i = 0; i < nu; ++i)
            extent = std::max({extent, std::abs(row[i].x), std::abs(row[i].y), std::abs(row[i].z)});
    }
    const float tiny = static_cast<float>(1e-6 * (extent > 0 ? extent * extent : 1.0));

    const KernelJob job{netF_.data(),
                        nv,
                        stride_,
                        spec_.orderV,
                        sv_,
                        wv_.data(),
                        dwv_.data(),
                        firstV_.data(),
                        chunks_.data(),
                        static_cast<int>(chunks_.size()),
                        weights_.data(),
                        curve_.data(),
                        out.data(),
                        tiny * tiny,
                        degenerateRow_.data()};
    kernel_(job);
    // Rows of samples on a collapsed end row (a pole) need the limit normal too: there du is
    // float rounding noise that the threshold cannot tell from a tiny real tangent.
    if (collapsedRow(net, 0, extent)) degenerateRow_[0] = 1;
    if (collapsedRow(net, nv - 1, extent)) degenerateRow_[sv_ - 1] = 1;
    for (int b = 0; b < sv_; ++b)
        if (degenerateRow_[b]) fixDegenerateRow(net, b, out);
}

bool Tessellator::collapsedRow(std::span<const glm::dvec3> net, int j, double extent) const {
    const glm::dvec3* row = net.data() + static_cast<std::size_t>(spec_.nu) * j;
    for (int i = 1; i < spec_.nu; ++i)
        if (glm::length(row[i] - row[0]) > 1e-9 * extent) return false;
    return true;
}

void Tessellator::fixDegenerateRow(std::span<const glm::dvec3> net, int b,
                                   std::span<float> out) const {
    // Rare (a collapsed row such as a pole): redo the row's normals exactly in double.
    const BSplineSurface surface(spec_, std::vector<glm::dvec3>(net.begin(), net.end()));
    for (int a = 0; a < su_; ++a) {
        float* o = out.data() + static_cast<std::size_t>(kFloatsPerVertex) * (a + su_ * b);
        const SurfacePoint p = surface.evaluate(sampleU(a), sampleV(b));
        const glm::dvec3 m = limitNormal(p.du, p.dv, p.duv, p.duu, sampleV(b));
        o[3] = static_cast<float>(m.x);
        o[4] = static_cast<float>(m.y);
        o[5] = static_cast<float>(m.z);
    }
}

std::vector<float> Tessellator::evaluate(std::span<const glm::dvec3> net) const {
    std::vector<float> out(static_cast<std::size_t>(kFloatsPerVertex) * su_ * sv_);
    evaluate(net, out);
    return out;
}

std::vector<std::uint32_t> Tessellator::triangleIndices() const {
    std::vector<std::uint32_t> idx;
    idx.reserve(static_cast<std::size_t>(6) * su_ * (sv_ - 1));
    for (int b = 0; b + 1 < sv_; ++b)
        for (int a = 0; a < su_; ++a) {
            const std::uint32_t a1 = (a + 1) % su_;
            const std::uint32_t p00 = a + su_ * b, p10 = a1 + su_ * b;
            const std::uint32_t p01 = a + su_ * (b + 1), p11 = a1 + su_ * (b + 1);
            // u grows towards +x at the front and v upwards, so (du, dv) is counter-clockwise
            // seen from outside.
            idx.insert(idx.end(), {p00, p10, p11, p00, p11, p01});
        }
    return idx;
}

}  // namespace articula
