#include "articula/tessellator.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>
#include <string>

namespace articula {

Tessellator::Tessellator(SurfaceSpec spec, int su, int sv) : spec_(spec), su_(su), sv_(sv) {
    if (auto e = checkSurfaceSpec(spec); !e.empty()) throw std::invalid_argument(e);
    if (su < 3 || sv < 2 || su > 4096 || sv > 4096)
        throw std::invalid_argument("tessellation " + std::to_string(su) + "x" +
                                    std::to_string(sv) +
                                    " is out of range (su in 3..4096, sv in 2..4096)");
    const PeriodicBasis bu(spec.nu, spec.orderU);
    const ClampedBasis bv(spec.nv, spec.orderV);
    const int ku = spec.orderU, kv = spec.orderV;
    wu_.assign(static_cast<std::size_t>(ku) * su, 0.f);
    dwu_ = wu_;
    for (int a = 0; a < su; ++a) {
        const BasisSpan s = bu.evaluate(sampleU(a));
        for (int k = 0; k < ku; ++k) {
            wu_[k * su + a] = static_cast<float>(s.value[k]);
            dwu_[k * su + a] = static_cast<float>(s.d1[k]);
        }
        if (uSpans_.empty() || uSpans_.back().first != s.first)
            uSpans_.push_back({a, a + 1, s.first});
        else
            uSpans_.back().end = a + 1;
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
    const std::size_t curve = static_cast<std::size_t>(spec.nu + kMaxOrder);
    curve_.assign(6 * curve, 0.f);
    row_.assign(9 * static_cast<std::size_t>(su), 0.f);
}

namespace {

// Contracts the (wrapped) curve arrays along u for one run of samples sharing `first`.
// C: 6 arrays (position xyz, v-derivative xyz), R: 9 arrays (position, du, dv).
template <int K>
inline void contractRun(const float* const* C, int first, int begin, int end, const float* w,
                        const float* dw, int su, float* const* R) {
    float c[6][K];
    for (int q = 0; q < 6; ++q)
        for (int k = 0; k < K; ++k) c[q][k] = C[q][first + k];
    for (int a = begin; a < end; ++a) {
        float p[3] = {0, 0, 0}, du[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
        for (int k = 0; k < K; ++k) {
            const float wk = w[k * su + a], dwk = dw[k * su + a];
            for (int q = 0; q < 3; ++q) {
                p[q] += wk * c[q][k];
                du[q] += dwk * c[q][k];
                dv[q] += wk * c[q + 3][k];
            }
        }
        for (int q = 0; q < 3; ++q) {
            R[q][a] = p[q];
            R[q + 3][a] = du[q];
            R[q + 6][a] = dv[q];
        }
    }
}

// The hot loop of one sample row, compiled for baseline x86-64 and for x86-64-v3
// (AVX2 + FMA); the loader picks the best at run time.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define ARTICULA_MULTIVERSION __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define ARTICULA_MULTIVERSION
#endif

struct RowJob {
    const glm::dvec3* net;
    int nu, ku, kv, su;
    const float* wv;
    const float* dwv;
    int firstV;
    const float* wu;
    const float* dwu;
    float* curve;  // 6 arrays of nu + kMaxOrder
    float* row;    // 9 arrays of su
    float* out;    // 6 floats per sample of this row
    const void* spans;
    int spanCount;
    float degenerate2;  // |du x dv|^2 below this is treated as degenerate
};

struct Run {
    int begin, end, first;
};

ARTICULA_MULTIVERSION
int tessellateRow(const RowJob& job) {
    const int nu = job.nu, stride = nu + kMaxOrder, su = job.su;
    float* C[6];
    for (int q = 0; q < 6; ++q) C[q] = job.curve + q * stride;
    for (int c = 0; c < nu; ++c)
        for (int q = 0; q < 6; ++q) C[q][c] = 0.f;
    for (int k = 0; k < job.kv; ++k) {
        const glm::dvec3* src = job.net + static_cast<std::size_t>(nu) * (job.firstV + k);
        const float w = job.wv[k], dw = job.dwv[k];
        for (int c = 0; c < nu; ++c) {
            const float x = static_cast<float>(src[c].x), y = static_cast<float>(src[c].y),
                        z = static_cast<float>(src[c].z);
            C[0][c] += w * x;
            C[1][c] += w * y;
            C[2][c] += w * z;
            C[3][c] += dw * x;
            C[4][c] += dw * y;
            C[5][c] += dw * z;
        }
    }
    for (int e = 0; e < job.ku; ++e)  // wrap so that a run never needs a modulo
        for (int q = 0; q < 6; ++q) C[q][nu + e] = C[q][e];

    float* R[9];
    for (int q = 0; q < 9; ++q) R[q] = job.row + q * su;
    const Run* runs = static_cast<const Run*>(job.spans);
    for (int s = 0; s < job.spanCount; ++s) {
        const Run& r = runs[s];
        switch (job.ku) {
            case 2: contractRun<2>(C, r.first, r.begin, r.end, job.wu, job.dwu, su, R); break;
            case 3: contractRun<3>(C, r.first, r.begin, r.end, job.wu, job.dwu, su, R); break;
            case 4: contractRun<4>(C, r.first, r.begin, r.end, job.wu, job.dwu, su, R); break;
            case 5: contractRun<5>(C, r.first, r.begin, r.end, job.wu, job.dwu, su, R); break;
            default: contractRun<6>(C, r.first, r.begin, r.end, job.wu, job.dwu, su, R); break;
        }
    }
    int degenerate = 0;
    float* out = job.out;
    for (int a = 0; a < su; ++a) {
        const float ux = R[3][a], uy = R[4][a], uz = R[5][a];
        const float vx = R[6][a], vy = R[7][a], vz = R[8][a];
        float nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        const float len2 = nx * nx + ny * ny + nz * nz;
        degenerate += len2 <= job.degenerate2;
        const float inv = 1.0f / std::sqrt(len2 > 0.f ? len2 : 1.f);
        out[6 * a + 0] = R[0][a];
        out[6 * a + 1] = R[1][a];
        out[6 * a + 2] = R[2][a];
        out[6 * a + 3] = nx * inv;
        out[6 * a + 4] = ny * inv;
        out[6 * a + 5] = nz * inv;
    }
    return degenerate;
}

}  // namespace

void Tessellator::evaluate(std::span<const glm::dvec3> net, std::span<float> out) const {
    const std::size_t want = static_cast<std::size_t>(spec_.nu) * spec_.nv;
    if (net.size() != want)
        throw std::invalid_argument("tessellator: net has " + std::to_string(net.size()) +
                                    " points, expected " + std::to_string(want));
    if (out.size() < static_cast<std::size_t>(kFloatsPerVertex) * su_ * sv_)
        throw std::invalid_argument("tessellator: output buffer too small");
    double extent = 0.0;
    for (const auto& p : net)
        extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    const float tiny = static_cast<float>(1e-6 * (extent > 0 ? extent * extent : 1.0));

    static_assert(sizeof(Run) == sizeof(USpan));
    RowJob job{net.data(), spec_.nu, spec_.orderU, spec_.orderV, su_, nullptr, nullptr, 0,
               wu_.data(), dwu_.data(), curve_.data(), row_.data(), nullptr, uSpans_.data(),
               static_cast<int>(uSpans_.size()), tiny * tiny};
    for (int b = 0; b < sv_; ++b) {
        job.wv = &wv_[static_cast<std::size_t>(b) * spec_.orderV];
        job.dwv = &dwv_[static_cast<std::size_t>(b) * spec_.orderV];
        job.firstV = firstV_[b];
        job.out = out.data() + static_cast<std::size_t>(kFloatsPerVertex) * su_ * b;
        if (tessellateRow(job) > 0) fixDegenerateRow(net, b, out, tiny * tiny);
    }
}

void Tessellator::fixDegenerateRow(std::span<const glm::dvec3> net, int b, std::span<float> out,
                                   float degenerate2) const {
    // Rare (a collapsed row such as a pole): redo those samples exactly in double.
    const BSplineSurface surface(spec_, std::vector<glm::dvec3>(net.begin(), net.end()));
    for (int a = 0; a < su_; ++a) {
        float* o = out.data() + static_cast<std::size_t>(kFloatsPerVertex) * (a + su_ * b);
        const SurfacePoint p = surface.evaluate(sampleU(a), sampleV(b));
        const glm::dvec3 n = glm::cross(p.du, p.dv);
        if (static_cast<float>(glm::dot(n, n)) > degenerate2) continue;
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
